// Bad housing-superelement input (case key housing, src/io/housing_reader.cpp) through the real
// hygear binary: the bundled wtg-1.5mw drivetrain and its Matrix Market K, M and interface map,
// copied to a scratch folder with one defect each. Exit 2 and one line naming the file that is
// wrong (the .mtx or interface file, or the case file for case keys), its line and the key.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

std::string bundled(const std::string& rel) {
  return read_text(std::string(HYGEAR_SOURCE_DIR) + "/" + rel);
}

// text with its 1-based line n (without its '\n') replaced by to.
std::string set_line(const std::string& text, int n, const std::string& to) {
  std::size_t begin = 0;
  for (int k = 1; k < n; ++k) {
    begin = text.find('\n', begin);
    if (begin == std::string::npos) throw std::logic_error("test setup: no such line");
    ++begin;
  }
  const std::size_t end = text.find('\n', begin);
  if (begin >= text.size() || end == std::string::npos)
    throw std::logic_error("test setup: no such line");
  return text.substr(0, begin) + to + text.substr(end);
}

// The first n lines of text.
std::string first_lines(const std::string& text, int n) {
  std::size_t end = 0;
  for (int k = 0; k < n; ++k) end = text.find('\n', end) + 1;
  return text.substr(0, end);
}

// The bundled drivetrain with its housing files in a scratch folder: edit one of the four texts,
// then check().
struct HousingCase {
  TempDir dir;
  std::string yaml, stiffness, mass, interface;

  HousingCase()
      : yaml(bundled("cases/wtg-1.5mw-drivetrain/case.yaml")),
        stiffness(bundled("meshes/housing/wtg-1.5mw/stiffness.mtx")),
        mass(bundled("meshes/housing/wtg-1.5mw/mass.mtx")),
        interface(bundled("meshes/housing/wtg-1.5mw/interface.txt")) {
    // Relative to the case file, as in the bundled case: they resolve into the scratch folder.
    for (const char* f : {"stiffness.mtx", "mass.mtx", "interface.txt"})
      yaml = replace_once(yaml, std::string("../../meshes/housing/wtg-1.5mw/") + f, f);
  }

  CliResult check() const {
    write_text(dir / "case.yaml", yaml);
    write_text(dir / "stiffness.mtx", stiffness);
    write_text(dir / "mass.mtx", mass);
    write_text(dir / "interface.txt", interface);
    return run_cli({"check", dir / "case.yaml", "--quiet"}, dir);
  }

  // The error is expected in file (a name inside the scratch folder) at line (0: none).
  void expect(const std::string& file, int line, const std::string& key,
              const std::vector<std::string>& words) const {
    expect_input_error(check(), error_prefix(dir / file, line, key), words);
  }
};

// Lines of the bundled files the sections edit (REQUIREs check what they hold).
constexpr int kHeader = 1, kSize = 6, kEntry12 = 8;       // stiffness.mtx (kHeader: mass.mtx too)
constexpr int kMass11 = 7;                                // mass.mtx: "1 1 939.69..."
constexpr int kCarrierX = 4, kCarrierY = 5, kHssRy = 38;  // interface.txt

}  // namespace

TEST_CASE("the housing baseline passes check", "[cli][input][housing]") {
  const HousingCase c;
  const CliResult r = c.check();
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
}

TEST_CASE("bad housing case keys name the case file, the line and the key",
          "[cli][input][housing]") {
  HousingCase c;
  SECTION("a missing stiffness file") {
    c.yaml = replace_once(c.yaml, "stiffness: stiffness.mtx", "stiffness: missing.mtx");
    c.expect("case.yaml", line_of(c.yaml, "stiffness: missing.mtx"), "housing.stiffness",
             {c.dir / "missing.mtx", "no such file"});
  }
  SECTION("a misspelt key") {
    c.yaml = replace_once(c.yaml, "stiffness: stiffness.mtx", "stifness: stiffness.mtx");
    c.expect("case.yaml", line_of(c.yaml, "stifness:"), "housing.stifness",
             {"unknown key", "did you mean 'stiffness'"});
  }
  SECTION("both a damping matrix and Rayleigh coefficients") {
    c.yaml = replace_once(c.yaml, "  rayleigh_beta:", "  damping: mass.mtx\n  rayleigh_beta:");
    c.expect("case.yaml", line_of(c.yaml, "rayleigh_beta:"), "housing.rayleigh_beta",
             {"either a damping matrix or Rayleigh coefficients"});
  }
}

TEST_CASE("bad housing matrices name the .mtx file, the line and the key",
          "[cli][input][housing]") {
  HousingCase c;
  const std::string k = "housing.stiffness", m = "housing.mass";
  REQUIRE(first_lines(c.stiffness, 1) == "%%MatrixMarket matrix coordinate real general\n");
  REQUIRE(set_line(c.stiffness, kSize, "") == replace_once(c.stiffness, "\n59 59 1249\n", "\n\n"));
  REQUIRE(set_line(c.stiffness, kEntry12, "") ==
          replace_once(c.stiffness, "\n1 2 237551667.54192525\n", "\n\n"));
  SECTION("a bad Matrix Market header") {
    c.stiffness = set_line(c.stiffness, kHeader, "%%MatrixMarket matrix array real general");
    c.expect("stiffness.mtx", kHeader, k,
             {"expected '%%MatrixMarket matrix coordinate real general'", "array"});
  }
  SECTION("a size line that is not 'rows cols entries'") {
    c.stiffness = set_line(c.stiffness, kSize, "59 59");
    c.expect("stiffness.mtx", kSize, k, {"size line 'rows columns entries'", "got '59 59'"});
  }
  SECTION("a non-square matrix") {
    c.stiffness = set_line(c.stiffness, kSize, "59 60 1249");
    c.expect("stiffness.mtx", kSize, k, {"must be square", "59 x 60"});
  }
  SECTION("an entry with a non-numeric value") {
    c.stiffness = set_line(c.stiffness, kEntry12, "1 2 stiff");
    c.expect("stiffness.mtx", kEntry12, k, {"'row column value'", "got '1 2 stiff'"});
  }
  SECTION("an entry outside the matrix") {
    c.stiffness = set_line(c.stiffness, kEntry12, "60 2 237551667.54192525");
    c.expect("stiffness.mtx", kEntry12, k, {"entry (60, 2) outside the 59 x 59 matrix"});
  }
  SECTION("a truncated file") {
    const int kept = line_count(c.stiffness) - 10;  // 1239 of the 1249 entries
    c.stiffness = first_lines(c.stiffness, kept);
    c.expect("stiffness.mtx", kept, k, {"ends after 1239 of its 1249 entries"});
  }
  SECTION("more entries than the size line announces") {
    c.stiffness += "1 1 5.0e9\n";
    c.expect("stiffness.mtx", line_count(c.stiffness), k, {"more entries than the 1249"});
  }
  SECTION("a size line with more than three numbers") {
    c.stiffness = set_line(c.stiffness, kSize, "59 59 1249 7");
    c.expect("stiffness.mtx", kSize, k, {"size line", "got '59 59 1249 7'"});
  }
  SECTION("a symmetric file with an entry above the diagonal") {
    c.stiffness = set_line(c.stiffness, kHeader, "%%MatrixMarket matrix coordinate real symmetric");
    c.expect("stiffness.mtx", kEntry12, k, {"entry (1, 2) above the diagonal", "lower triangle"});
  }
  SECTION("a file that ends before its size line") {
    c.stiffness = first_lines(c.stiffness, kSize - 1);
    c.expect("stiffness.mtx", kSize - 1, k, {"ends before the size line"});
  }
  SECTION("a size line announcing no entries") {
    c.stiffness = first_lines(set_line(c.stiffness, kSize, "59 59 0"), kSize);
    c.expect("stiffness.mtx", kSize, k, {"no entries"});
  }
  SECTION("an empty file") {
    c.stiffness = "";
    c.expect("stiffness.mtx", 0, k, {"empty file"});
  }
  SECTION("an asymmetric stiffness") {
    c.stiffness = set_line(c.stiffness, kEntry12, "1 2 2.0e9");
    c.expect("stiffness.mtx", 0, k, {"not symmetric"});
  }
  SECTION("a mass matrix of another size than the stiffness") {
    c.mass = "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1.0\n2 2 1.0\n";
    c.expect("mass.mtx", 0, m, {"has 2 coordinates, the stiffness 59"});
  }
  SECTION("a mass matrix that is not positive definite") {
    REQUIRE(set_line(c.mass, kMass11, "") ==
            replace_once(c.mass, "\n1 1 939.69921544780254\n", "\n\n"));
    c.mass = set_line(c.mass, kMass11, "1 1 -939.69921544780254");
    c.expect("mass.mtx", 0, m, {"not positive definite"});
  }
  SECTION("a bad header in the mass file names the mass file") {
    c.mass = set_line(c.mass, kHeader, "%%MatrixMarket matrix coordinate complex general");
    c.expect("mass.mtx", kHeader, m, {"complex"});
  }
}

TEST_CASE("a bad housing interface map names its file, the line and the key",
          "[cli][input][housing]") {
  HousingCase c;
  const std::string key = "housing.interface";
  REQUIRE(set_line(c.interface, kCarrierX, "") ==
          replace_once(c.interface, "\n1 carrier-bearing x\n", "\n\n"));
  REQUIRE(set_line(c.interface, kCarrierY, "") ==
          replace_once(c.interface, "\n2 carrier-bearing y\n", "\n\n"));
  REQUIRE(set_line(c.interface, kHssRy, "") ==
          replace_once(c.interface, "\n35 hss-b ry\n", "\n\n"));
  SECTION("an unknown bearing, with the bearings to ground listed") {
    c.interface = set_line(c.interface, kCarrierX, "1 carrier-baring x");
    const CliResult r = c.check();
    expect_input_error(
        r, error_prefix(c.dir / "interface.txt", kCarrierX, key),
        {"no bearing is called 'carrier-baring'",
         "bearings to ground: main-a, main-b, carrier-bearing, lss-a", "generator-bearings"});
    CHECK_THAT(r.err, !Catch::Contains("planet1-bearing"));
  }
  SECTION("a bad direction word") {
    c.interface = set_line(c.interface, kCarrierX, "1 carrier-bearing q");
    c.expect("interface.txt", kCarrierX, key, {"direction 'q'", "x, y, z, rx, ry, rz"});
  }
  SECTION("a row beyond the superelement") {
    c.interface = set_line(c.interface, kHssRy, "60 hss-b ry");
    c.expect("interface.txt", kHssRy, key, {"row '60'", "59-coordinate superelement"});
  }
  SECTION("row 0 (rows are 1-based)") {
    c.interface = set_line(c.interface, kHssRy, "0 hss-b ry");
    c.expect("interface.txt", kHssRy, key, {"row '0'", "1-based"});
  }
  SECTION("a row named twice") {
    c.interface = set_line(c.interface, kCarrierY, "1 carrier-bearing y");
    c.expect("interface.txt", kCarrierY, key, {"row 1 is named twice"});
  }
  SECTION("a bearing direction named twice") {
    c.interface = set_line(c.interface, kCarrierY, "2 carrier-bearing x");
    c.expect("interface.txt", kCarrierY, key,
             {"bearing 'carrier-bearing' direction x is named twice"});
  }
  SECTION("a line with too few fields") {
    c.interface = set_line(c.interface, kCarrierY, "2 carrier-bearing");
    c.expect("interface.txt", kCarrierY, key, {"expected '<row> <bearing> <direction>'"});
  }
  SECTION("a bearing between two bodies") {
    c.interface = set_line(c.interface, kCarrierX, "1 planet1-bearing x");
    c.expect("interface.txt", kCarrierX, key, {"'planet1-bearing' joins two bodies"});
  }
  SECTION("only comments") {
    c.interface = first_lines(c.interface, kCarrierX - 1);
    c.expect("interface.txt", 0, key, {"names no interface row"});
  }
}
