// Bad FE-ring input through the real hygear binary (issue 10): exit 2 and one line naming the
// file, the line and the key; the baseline is cases/wtg-1.5mw with its flexible_rings block.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

std::string baseline() {
  return read_text(std::string(HYGEAR_SOURCE_DIR) + "/cases/wtg-1.5mw/case.yaml");
}

CliResult check(const TempDir& dir, const std::string& text,
                const std::vector<std::string>& extra = {"--ring", "fe"}) {
  const std::string file = dir / "case.yaml";
  write_text(file, text);
  std::vector<std::string> args = {"check", file, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args, dir);
}

// `check --ring fe` with the plane-stress rim of the baseline, its mesh replaced by `mesh`.
CliResult check_mesh(const TempDir& dir, const std::string& mesh) {
  return check(dir, baseline(),
               {"--ring", "fe", "--set", "flexible_rings.0.rim=plane_stress", "--set",
                "flexible_rings.0.mesh=" + mesh});
}

}  // namespace

TEST_CASE("the FE ring baseline passes check, rigid and flexible", "[cli][input][ring]") {
  TempDir dir;
  CHECK(check(dir, baseline()).exit_code == 0);
  CHECK(check(dir, baseline(), {}).exit_code == 0);
  // (The bundled plane-stress meshes pass check: cases/plane-stress-rim in tests/CMakeLists.txt.)
}

TEST_CASE("bad flexible_rings values name the file, the line and the key", "[cli][input][ring]") {
  TempDir dir;
  const std::string file = dir / "case.yaml";
  SECTION("a negative rim thickness") {
    const std::string bad =
        replace_once(baseline(), "rim_thickness: 0.041853", "rim_thickness: -0.04");
    expect_input_error(
        check(dir, bad),
        error_prefix(file, line_of(bad, "rim_thickness: -0.04"), "flexible_rings.0.rim_thickness"),
        {"positive", "m"});
  }
  SECTION("a misspelt key, with a suggestion") {
    const std::string bad =
        replace_once(baseline(), "rim_thickness: 0.041853", "rim_thicknes: 0.041853");
    expect_input_error(
        check(dir, bad),
        error_prefix(file, line_of(bad, "rim_thicknes:"), "flexible_rings.0.rim_thicknes"),
        {"unknown key", "did you mean 'rim_thickness'"});
  }
  SECTION("a ring body that does not exist") {
    const std::string bad = replace_once(baseline(), "  - body: ring ", "  - body: rim ");
    expect_input_error(check(dir, bad),
                       error_prefix(file, line_of(bad, "- body: rim "), "flexible_rings.0.body"),
                       {"rim"});
  }
  SECTION("a fixed outer surface with a stiffness") {
    const std::string bad =
        replace_once(baseline(), "    poisson_ratio: 0.3\n    supports:",
                     "    poisson_ratio: 0.3\n    foundation: {fixed: true, radial: 1.0e9}\n"
                     "    supports:");
    expect_input_error(check(dir, bad),
                       error_prefix(file, line_of(bad, "foundation: {fixed"),
                                    "flexible_rings.0.foundation.radial"),
                       {"fixed", "no foundation stiffness"});
  }
  SECTION("a support without stiffness") {
    const std::string bad =
        replace_once(baseline(), "radial: 2.0e9, tangential: 2.0e9", "radial: 0, tangential: 0");
    expect_input_error(check(dir, bad),
                       error_prefix(file, line_of(bad, "radial: 0, tangential: 0"),
                                    "flexible_rings.0.supports.radial"),
                       {"stiffness"});
  }
  SECTION("a flexible ring on a body that is not a ring gear") {
    const std::string bad = replace_once(baseline(), "  - body: ring ", "  - body: sun ");
    expect_input_error(check(dir, bad),
                       error_prefix(file, line_of(bad, "- body: sun "), "flexible_rings.0.body"),
                       {"not a ring gear"});
  }
}

TEST_CASE("the FE ring asked for without a flexible ring, or in the torsional set, is refused",
          "[cli][input][ring]") {
  TempDir dir;
  const std::string text = baseline();
  const std::string no_ring =
      text.substr(0, text.find("\nflexible_rings:")) + text.substr(text.find("\nbearings:"));
  const CliResult r = check(dir, no_ring);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("model.ring"));
  CHECK_THAT(r.err, Catch::Contains("flexible_rings"));
  const CliResult t = check(dir, text, {"--ring", "fe", "--set", "model.dof_set=torsional"});
  CHECK(t.exit_code == 2);
  CHECK_THAT(t.err, Catch::Contains("model.dof_set"));
  CHECK_THAT(t.err, Catch::Contains("FE ring"));
  const CliResult w = check(dir, text, {"--ring", "flexible"});
  CHECK(w.exit_code == 2);
  CHECK_THAT(w.err, Catch::Contains("--ring"));
}

namespace {

// meshes/make_ring_mesh.py with args into dir/name.
std::string generated(const TempDir& dir, const std::string& name, const std::string& args) {
  const std::string file = dir / name;
  const std::string cmd = "/usr/bin/python3 " + std::string(HYGEAR_SOURCE_DIR) +
                          "/meshes/make_ring_mesh.py " + args + " -o " + file + " > /dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return file;
}

}  // namespace

TEST_CASE("bad plane-stress rim meshes: exit 2 naming the mesh file and the entity",
          "[cli][input][ring][gmsh]") {
  TempDir dir;
  const std::string bundled = std::string(HYGEAR_SOURCE_DIR) + "/meshes/wtg-1.5mw-ring-2d.msh";
  SECTION("a mesh file that does not exist") {
    const CliResult r = check_mesh(dir, dir / "none.msh");
    expect_input_error(r, "error: " + (dir / "none.msh"), {});
  }
  SECTION("a plain annulus: no tooth flanks") {
    const std::string f = generated(dir, "annulus.msh", "--annulus 0.73 0.04 --size 0.05");
    expect_input_error(check_mesh(dir, f), "error: " + f, {"flanks", "missing"});
  }
  SECTION("a 3-D mesh where the rim is plane stress") {
    const std::string f =
        generated(dir, "solid.msh", "--annulus 0.73 0.04 --size 0.08 --dim 3 --layers 1");
    expect_input_error(check_mesh(dir, f), "error: " + f, {"2-D"});
  }
  SECTION("an inverted quadrangle") {
    // The first quadrangle of the rim with two corners swapped: the row after the first block
    // header "2 <entity> 3 <count>" (2-D cells of type 3) of $Elements.
    std::string text = read_text(bundled);
    std::size_t row = text.find("$Elements");
    for (;;) {
      row = text.find('\n', row) + 1;
      if (row == 0 || row >= text.size()) FAIL("no block of quadrangles in " << bundled);
      std::istringstream header(text.substr(row, text.find('\n', row) - row));
      long dim = 0, entity = 0, type = 0, count = 0;
      std::string rest;
      if (header >> dim >> entity >> type >> count && !(header >> rest) && dim == 2 && type == 3)
        break;
    }
    row = text.find('\n', row) + 1;
    const std::size_t end = text.find('\n', row);
    std::istringstream in(text.substr(row, end - row));
    long tag, a, b, c, d;
    REQUIRE(in >> tag >> a >> b >> c >> d);
    text.replace(row, end - row,
                 std::to_string(tag) + " " + std::to_string(a) + " " + std::to_string(d) + " " +
                     std::to_string(c) + " " + std::to_string(b));
    const std::string f = dir / "inverted.msh";
    write_text(f, text);
    const int line = static_cast<int>(std::count(text.begin(), text.begin() + row, '\n')) + 1;
    expect_input_error(check_mesh(dir, f), error_prefix(f, line, "$Elements"),
                       {"element " + std::to_string(tag), "inverted"});
  }
  SECTION("a beam key in a block that describes only the plane-stress rim") {
    std::string text = replace_once(baseline(), "    rim_thickness: 0.041853",
                                    "    rim: plane_stress\n    elements: 100");
    text = replace_once(text, "../../meshes/wtg-1.5mw-ring-2d.msh", bundled);
    const std::string file = dir / "case.yaml";
    write_text(file, text);
    expect_input_error(
        run_cli({"check", file, "--quiet", "--ring", "fe"}, dir),
        error_prefix(file, line_of(text, "elements: 100"), "flexible_rings.0.elements"),
        {"beam rim", "plane-stress rim does not use it"});
  }
  SECTION("more supports than the mesh has support arcs") {
    // 48 supports on the 24 arcs: every other support finds no node of the group.
    const CliResult r =
        check(dir, baseline(),
              {"--ring", "fe", "--set", "flexible_rings.0.rim=plane_stress", "--set",
               "flexible_rings.0.mesh=" + bundled, "--set", "flexible_rings.0.supports.count=48"});
    expect_input_error(r, "error: " + (dir / "case.yaml"),
                       {"flexible_rings.0.supports", "support 2", "no node", bundled});
  }
  SECTION("a mesh with another tooth count than the ring gear's") {
    const std::string f = generated(
        dir, "teeth98.msh", "--teeth 98 --module 0.0142 --rim 0.04 --size 0.05 --supports 24");
    // (The mesh came from --set, so the command line is named.)
    expect_input_error(check_mesh(dir, f), "error: command line: key 'flexible_rings.0.mesh': ",
                       {f, "98 tooth spaces", "99 teeth"});
  }
}

namespace {

// The mesh file's text with every node moved axially by dz [m] (the coordinate rows of
// $Nodes: after each entity block's header "dim tag parametric count", count tag rows, then
// count rows "x y z").
std::string shifted_axially(const std::string& text, double dz) {
  std::istringstream in(text);
  std::ostringstream out;
  out.precision(17);
  std::string line;
  bool nodes = false;
  long tags = 0, coords = 0, pending = 0;
  bool first = true;
  while (std::getline(in, line)) {
    if (line == "$Nodes")
      nodes = true, first = true;
    else if (line == "$EndNodes")
      nodes = false;
    else if (nodes && first)
      first = false;  // numEntityBlocks numNodes minTag maxTag
    else if (nodes && tags == 0 && coords == 0) {
      std::istringstream h(line);
      long dim, entity, parametric;
      h >> dim >> entity >> parametric >> pending;
      tags = coords = pending;
    } else if (nodes && tags > 0) {
      --tags;
    } else if (nodes && coords > 0) {
      std::istringstream c(line);
      double x, y, z;
      c >> x >> y >> z;
      out << x << " " << y << " " << z + dz << "\n";
      --coords;
      continue;
    }
    out << line << "\n";
  }
  return out.str();
}

CliResult check_solid(const TempDir& dir, const std::string& text,
                      const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"--ring", "fe", "--set", "flexible_rings.0.rim=solid"};
  args.insert(args.end(), extra.begin(), extra.end());
  return check(dir, text, args);
}

}  // namespace

TEST_CASE("bad 3-D rim input: exit 2 naming the mesh file, the key and the entity",
          "[cli][input][ring][gmsh]") {
  TempDir dir;
  const std::string coarse = generated(
      dir, "ring3d.msh",
      "--teeth 99 --module 0.0140714 --pressure-angle 20.1587 --rim 0.041853 --supports 24 "
      "--dim 3 --size 0.08 --face-width 0.31739 --layers 1");
  const std::string mesh = "flexible_rings.0.mesh_3d=" + coarse;
  SECTION("a 2-D mesh where the rim is solid") {
    const std::string flat = std::string(HYGEAR_SOURCE_DIR) + "/meshes/wtg-1.5mw-ring-2d.msh";
    expect_input_error(check_solid(dir, baseline(), {"--set", "flexible_rings.0.mesh_3d=" + flat}),
                       "error: " + flat, {"3-D mesh is needed", "2-D"});
  }
  SECTION("a 3-D mesh off the ring's mid-plane") {
    const std::string f = dir / "shifted.msh";
    write_text(f, shifted_axially(read_text(coarse), 0.01));
    expect_input_error(
        check_solid(dir, baseline(), {"--set", "flexible_rings.0.mesh_3d=" + f}),
        "error: command line: key 'flexible_rings.0.mesh_3d': ", {f, "centre it axially", "z = 0"});
  }
  SECTION("no axial stiffness to hold the rim") {
    const std::string text = replace_once(baseline(), ", axial: 2.0e9}", "}");
    expect_input_error(check_solid(dir, text, {"--set", mesh}),
                       error_prefix(dir / "case.yaml", line_of(text, "    supports: {count: 24"),
                                    "flexible_rings.0.supports"),
                       {"axial stiffness", "supports.axial", "foundation.axial"});
  }
  SECTION("a face width other than the mesh's") {
    expect_input_error(
        check_solid(dir, baseline(), {"--set", mesh, "--set", "flexible_rings.0.face_width=0.2"}),
        "error: command line: key 'flexible_rings.0.face_width': ",
        {"0.317", "wide axially", "leave face_width out"});
  }
}
