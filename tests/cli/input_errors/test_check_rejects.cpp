// `hygear check` rejects what an analysis would reject later (issue 8, item 4): the torque CSV,
// stiffness_variation values, integrator parameters, non-finite derived quantities, pointed
// teeth, a ring outer diameter inside the teeth and too many modes. Each bad case exits with code
// 2, prints one line "error: FILE:LINE[:COLUMN]: key 'dotted.key': ..." and, run with `run`,
// leaves no summary.json behind.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;
using Catch::Contains;
using Catch::StartsWith;

namespace {

// One stage from tooth data (sun-planet stiffness varying), one parallel mesh with a profile
// shift, a torque CSV and all three analyses. Valid as it stands.
const std::string kBaseline = R"yaml(name: rejects
model: {dof_set: planar}
bodies:
  - {name: carrier, mass: 50, inertia: 2}
  - {name: ring, fixed: true}
  - {name: sun}
  - {name: g1}
  - {name: g2}
planetary_stages:
  - name: ps
    sun: sun
    ring: ring
    carrier: carrier
    teeth: {sun: 20, planet: 31, ring: 82}
    normal_module: 0.004
    face_width: 0.05
    planets: {count: 3}
    planet_bearing: {radial: 1.0e9}
    sun_planet: {stiffness_variation: {type: fourier, cos: [0.1], sin: [0.05]}}
meshes:
  - name: g1-g2
    gears: [g1, g2]
    teeth: [60, 20]
    normal_module: 0.003
    face_width: 0.04
    profile_shift: [0, 0.2]
bearings:
  - {name: sun-bearing, body: sun, radial: 1.0e8}
  - {name: carrier-bearing, body: carrier, radial: 1.0e9}
  - {name: g1-bearing, body: g1, radial: 1.0e9}
  - {name: g2-bearing, body: g2, radial: 1.0e9}
shafts:
  - {name: s1, bodies: [sun, g1], torsion: 1.0e7}
loads:
  input: {body: carrier, torque: 1000, speed_rpm: 20, csv: torque.csv}
  output: {body: g2}
analyses:
  static: {}
  modal: {count: 5}
  transient: {integrator: hht, rho_inf: 0.8, duration: 0.01}
)yaml";

const std::string kGoodCsv = "time_s,torque_Nm\n0,1000\n1,1100\n";

/// Writes the case (and the torque CSV) into dir and returns the case file's path.
std::string write_case(const TempDir& dir, const std::string& text,
                       const std::string& csv = kGoodCsv) {
  write_text(dir / "torque.csv", csv);
  write_text(dir / "case.yaml", text);
  return dir / "case.yaml";
}

/// `check` fails with exit code 2 and one line starting with prefix and holding every word;
/// `run` fails the same way and writes no summary.json.
void expect_rejected(const TempDir& dir, const std::string& prefix,
                     const std::vector<std::string>& words) {
  expect_input_error(run_cli({"check", dir / "case.yaml", "--quiet"}, dir), prefix, words);

  const CliResult run = run_cli({"run", dir / "case.yaml", "--quiet", "-o", dir / "out"}, dir);
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, StartsWith(prefix));
  CHECK_FALSE(fs::exists(dir.path() / "out" / "summary.json"));
}

/// The prefix of an error in the torque CSV: "error: CSV:LINE:COLUMN: key 'loads.input.csv': ".
std::string csv_prefix(const TempDir& dir, int line, int column) {
  return "error: " + (dir / "torque.csv") + ":" + std::to_string(line) + ":" +
         std::to_string(column) + ": key 'loads.input.csv': ";
}

}  // namespace

TEST_CASE("the baseline of the check-rejects tests passes check", "[cli][input][check]") {
  TempDir dir;
  const CliResult r = run_cli({"check", write_case(dir, kBaseline), "--quiet"}, dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("case OK"));
}

// ---- the torque CSV ----

TEST_CASE("check reads the whole torque CSV and names its file, line, column and the case key",
          "[cli][input][check][csv]") {
  struct Bad {
    const char* what;
    std::string csv;
    int line, column;
    std::vector<std::string> words;
  };
  const std::vector<Bad> bad = {
      {"empty file", "", 1, 1, {"no header line"}},
      {"header only", "time_s,torque_Nm\n", 1, 1, {"no data rows"}},
      {"text in a number cell",
       "time_s,torque_Nm\n0,1000\n1,abc\n",
       3,
       3,
       {"column 'torque_Nm'", "'abc' is not a finite number"}},
      {"nan", "time_s,torque_Nm\n0,nan\n", 2, 3, {"'nan' is not a finite number"}},
      {"inf", "time_s,torque_Nm\ninf,1000\n", 2, 1, {"column 'time_s'", "'inf'"}},
      {"overflow", "time_s,torque_Nm\n0,1e400\n", 2, 3, {"'1e400'", "out of the range"}},
      {"decreasing time",
       "time_s,torque_Nm\n0,1\n2,1\n1,1\n",
       4,
       1,
       {"time must increase strictly", "1 s follows 2 s"}},
      {"repeated time", "time_s,torque_Nm\n0,1\n0,2\n", 3, 1, {"time must increase strictly"}},
      {"short row", "time_s,torque_Nm\n0,1\n1\n", 3, 2, {"missing value"}},
      {"short row beyond the used columns",
       "time_s,torque_Nm,note\n0,1,a\n1,2\n",
       3,
       4,
       {"missing value", "the header has 3"}},
      {"duplicate column", "time_s,torque_Nm,Torque_Nm\n0,1,2\n", 1, 18, {"column appears twice"}},
      {"semicolon separator", "time_s;torque_Nm\n0;1000\n", 1, 1, {"separated by ','"}},
      {"decimal comma", "time_s,torque_Nm\n0,1000,5\n", 2, 8, {"decimal comma"}},
      {"binary content",
       "time_s,torque_Nm\n0,1000\n\x01\x02\xff\xfe,3\n",
       3,
       1,
       {"not a text CSV file"}},
      {"NUL byte",
       std::string("time_s,torque_Nm\n0,10", 22) + std::string(1, '\0') + "0\n",
       2,
       5,
       {"NUL byte"}},
      {"invalid UTF-8", "time_s,torque_Nm\n0,1000 \xc3\n", 2, 8, {"not UTF-8"}},
  };
  for (const Bad& b : bad) {
    SECTION(b.what) {
      TempDir dir;
      write_case(dir, kBaseline, b.csv);
      expect_rejected(dir, csv_prefix(dir, b.line, b.column), b.words);
    }
  }
}

// ---- stiffness_variation ----

TEST_CASE("a stiffness variation that turns negative is reported on the key the user wrote",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text = replace_once(kBaseline, "cos: [0.1]", "cos: [1.5]");
  write_case(dir, text);
  expect_rejected(dir,
                  error_prefix(dir / "case.yaml", line_of(text, "sun_planet:"),
                               "planetary_stages.ps.sun_planet.stiffness_variation"),
                  {"mesh stiffness becomes negative"});
}

TEST_CASE("stiffness table angles outside 0 to 360 degrees name phase_deg in the case file",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text =
      replace_once(kBaseline, "    profile_shift: [0, 0.2]\n",
                   "    profile_shift: [0, 0.2]\n    stiffness_variation:\n      type: table\n"
                   "      phase_deg: [0, 400]\n      stiffness: [1.0e9, 2.0e9]\n");
  write_case(dir, text);
  expect_rejected(dir,
                  error_prefix(dir / "case.yaml", line_of(text, "phase_deg: [0, 400]"),
                               "meshes.g1-g2.stiffness_variation.phase_deg"),
                  {"must lie in [0, 2 pi)", "degrees"});
}

// ---- integrator parameters ----

TEST_CASE("HHT with rho_inf below 1/2 is an input error naming analyses.transient.rho_inf",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text = replace_once(kBaseline, "rho_inf: 0.8", "rho_inf: 0.3");
  write_case(dir, text);
  expect_rejected(
      dir,
      error_prefix(dir / "case.yaml", line_of(text, "transient:"), "analyses.transient.rho_inf"),
      {"HHT needs rho_inf in [1/2, 1]", "0.3"});
}

// ---- derived quantities ----

TEST_CASE("a face width that makes the ISO stiffness infinite is reported on face_width",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text = replace_once(kBaseline, "face_width: 0.04", "face_width: 1.0e300");
  write_case(dir, text);
  expect_rejected(dir,
                  error_prefix(dir / "case.yaml", line_of(text, "face_width: 1.0e300"),
                               "meshes.g1-g2.face_width"),
                  {"stiffness", "inf", "face width is too large"});
}

TEST_CASE("a stage face width that makes the stiffness infinite names the stage key",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text = replace_once(kBaseline, "face_width: 0.05", "face_width: 1.0e300");
  write_case(dir, text);
  expect_rejected(dir,
                  error_prefix(dir / "case.yaml", line_of(text, "face_width: 1.0e300"),
                               "planetary_stages.ps.face_width"),
                  {"sun-planet pair", "not a finite positive number"});
}

TEST_CASE("a density that makes the derived masses infinite is reported on model.density",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text = replace_once(kBaseline, "model: {dof_set: planar}",
                                        "model: {dof_set: planar, density: 1.0e308}");
  write_case(dir, text);
  expect_rejected(dir, error_prefix(dir / "case.yaml", 0, "model.density"),
                  {"not finite", "density too large"});
}

// ---- pointed teeth ----

TEST_CASE("a profile shift that makes the teeth pointed is reported on profile_shift",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text =
      replace_once(kBaseline, "profile_shift: [0, 0.2]", "profile_shift: [0, 1.5]");
  write_case(dir, text);
  expect_rejected(dir,
                  error_prefix(dir / "case.yaml", line_of(text, "profile_shift: [0, 1.5]"),
                               "meshes.g1-g2.profile_shift"),
                  {"pointed teeth", "tip tooth thickness", "x2 = 1.5"});
}

TEST_CASE("a stage's pointed sun teeth name profile_shift.sun", "[cli][input][check]") {
  TempDir dir;
  // With a given centre distance the shifts only move the tips; x_s = 1.3 points the sun teeth
  // (z = 20: s_a = d_a (pi / 2z + 2 x tan(alpha) / z + inv(alpha) - inv(alpha_a)) = -0.24 mm;
  // x_s = 1.1 still leaves +0.4 mm).
  const std::string text = replace_once(kBaseline, "    face_width: 0.05\n",
                                        "    face_width: 0.05\n    center_distance: 0.102\n"
                                        "    profile_shift: {sun: 1.3}\n");
  write_case(dir, text);
  expect_rejected(dir,
                  error_prefix(dir / "case.yaml", line_of(text, "profile_shift: {sun: 1.3}"),
                               "planetary_stages.ps.profile_shift.sun"),
                  {"sun-planet pair", "gear 1 has pointed teeth"});
}

// ---- the two former exceptions of doc/case-format.md ----

TEST_CASE("a ring outer diameter inside its teeth is an input error", "[cli][input][check]") {
  TempDir dir;
  const std::string text =
      replace_once(kBaseline, "{name: ring, fixed: true}", "{name: ring, outer_diameter: 0.3}");
  write_case(dir, text);
  expect_rejected(dir,
                  error_prefix(dir / "case.yaml", line_of(text, "outer_diameter: 0.3"),
                               "bodies.ring.outer_diameter"),
                  {"must exceed inner radius"});
}

TEST_CASE("modal.count above what the method allows is reported when the case is read",
          "[cli][input][check]") {
  TempDir dir;
  const std::string text =
      replace_once(kBaseline, "modal: {count: 5}", "modal: {count: 30, method: shift-invert}");
  write_case(dir, text);
  // planar: 3 DOFs on each of carrier, sun, g1, g2 and 3 planets = 21; shift-invert gives 20.
  expect_rejected(
      dir,
      error_prefix(dir / "case.yaml", line_of(text, "modal: {count: 30"), "analyses.modal.count"),
      {"asks for 30 modes", "21 DOFs", "at most 20"});
}

TEST_CASE("a case name that would leave results/ is an input error naming the key",
          "[cli][input][check]") {
  for (const char* bad : {"../escape", "a/b", "..", "."}) {
    TempDir dir;
    const std::string text =
        replace_once(kBaseline, "name: rejects\n", std::string("name: '") + bad + "'\n");
    write_case(dir, text);
    expect_rejected(dir, error_prefix(dir / "case.yaml", 1, "name"), {"output folder"});
  }
}
