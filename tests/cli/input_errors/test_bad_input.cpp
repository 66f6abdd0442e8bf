// Bad input through the real hygear binary: each class of mistake must exit with code 2 and print
// one line "error: FILE:LINE: key 'dotted.key': what was expected" to stderr, and must not leave
// a summary.json behind. Every bad case is a small edit of one valid baseline case.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;
using Catch::Contains;
using Catch::StartsWith;

namespace {

// A GRC-like gearbox: one helical planetary stage with tooth data (masses derived) and two
// parallel helical stages. Valid as it stands; the tests break one thing at a time.
const std::string kBaseline = R"yaml(name: test-grc
model: {dof_set: helical}
bodies:
  - {name: carrier, mass: 500, inertia: 60}
  - {name: ring, fixed: true}
  - {name: sun}
  - {name: h1}
  - {name: h2}
  - {name: h3}
  - {name: h4}
planetary_stages:
  - name: ps
    sun: sun
    ring: ring
    carrier: carrier
    teeth: {sun: 21, planet: 39, ring: 99}
    normal_module: 0.010
    normal_pressure_angle_deg: 20
    helix_angle_deg: 7.5
    face_width: 0.2275
    sun_hand: left
    planets: {count: 3, bore_diameter: 0.1, position_errors: [{tangential: 50.0e-6}, {}, {}]}
    sun_planet: {damping_ratio: 0.05}
    ring_planet: {damping_ratio: 0.05}
    planet_bearing: {radial: 3.0e9, axial: 1.0e8}
meshes:
  - {name: h1-h2, gears: [h1, h2], teeth: [82, 23], normal_module: 0.00825, helix_angle_deg: 14, face_width: 0.2, hand: right, position_angle_deg: 0}
  - {name: h3-h4, gears: [h3, h4], teeth: [88, 22], normal_module: 0.005, helix_angle_deg: 14, face_width: 0.15, hand: left, position_angle_deg: 30}
bearings:
  - {name: carrier-bearing, body: carrier, radial: 2.0e9, axial: 5.0e8}
  - {name: h1-bearing, body: h1, radial: 1.0e9, axial: 5.0e8}
  - {name: h2-bearing, body: h2, radial: 1.0e9, axial: 5.0e8}
  - {name: h3-bearing, body: h3, radial: 1.0e9, axial: 5.0e8}
  - {name: h4-bearing, body: h4, radial: 1.0e9, axial: 5.0e8}
shafts:
  - {name: lss, bodies: [sun, h1], beam: {length: 0.8, outer_diameter: 0.15}}
  - {name: iss, bodies: [h2, h3], torsion: 5.0e7, radial: 1.0e9, axial: 1.0e9}
loads:
  input: {body: carrier, torque: 324.0e3, speed_rpm: 22.1}
  output: {body: h4}
analyses:
  static: {revolution_steps: 36}
  modal: {}
)yaml";

const std::string kAnalysesBlock = "analyses:\n  static: {revolution_steps: 36}\n  modal: {}\n";
const std::string kLoadsBlock =
    "loads:\n  input: {body: carrier, torque: 324.0e3, speed_rpm: 22.1}\n  output: {body: h4}\n";

/// Writes text as dir/case.yaml and returns its path.
std::string write_case(const TempDir& dir, const std::string& text) {
  const std::string file = dir / "case.yaml";
  write_text(file, text);
  return file;
}

/// `hygear check FILE --quiet extra...` on text written to a fresh case file in dir.
CliResult check_case(const TempDir& dir, const std::string& text,
                     const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"check", write_case(dir, text), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args, dir);
}

}  // namespace

// ---- positive controls: the checks below cannot pass vacuously ----

TEST_CASE("the valid baseline case passes check with exit code 0", "[cli][input]") {
  TempDir dir;
  const CliResult r = check_case(dir, kBaseline);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Contains("case OK"));
}

TEST_CASE("the shipped Lin & Parker case passes check when given as a folder", "[cli][input]") {
  TempDir dir;
  const CliResult r =
      run_cli({"check", std::string(HYGEAR_SOURCE_DIR) + "/cases/lin-parker-1999", "--quiet"}, dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("case OK"));
}

// ---- unknown keys ----

TEST_CASE("an unknown key is reported with its line and a did-you-mean suggestion",
          "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "mass: 500", "mas: 500");
  const std::string file = dir / "case.yaml";
  expect_input_error(check_case(dir, bad),
                     error_prefix(file, line_of(bad, "mas: 500"), "bodies.carrier.mas"),
                     {"unknown key", "did you mean 'mass'"});
}

TEST_CASE("an unknown key in a nested map is reported with its full dotted key", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "sun_planet: {damping_ratio: 0.05}",
                                       "sun_planet: {damping_ration: 0.05}");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "damping_ration"),
                                  "planetary_stages.ps.sun_planet.damping_ration"),
                     {"unknown key", "did you mean 'damping_ratio'"});
}

TEST_CASE("a misspelt top-level key is reported with its line and a suggestion", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "\nanalyses:", "\nanalysis:");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "analysis:"), "analysis"),
                     {"unknown key", "did you mean 'analyses'"});
}

TEST_CASE("an unrelated top-level key is reported with the list of allowed keys", "[cli][input]") {
  TempDir dir;
  const std::string bad = kBaseline + "gravity: 9.81\n";
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "gravity"), "gravity"),
                     {"unknown key", "expected one of", "bodies", "planetary_stages"});
}

// ---- missing required keys and dangling references ----

TEST_CASE("a stage without a carrier is reported as missing at the stage's line", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "    carrier: carrier\n", "");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "- name: ps"), "planetary_stages.ps.carrier"),
      {"missing"});
}

TEST_CASE("a reference to a non-existent body names the key and lists the bodies", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "body: h4, radial", "body: h5, radial");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "body: h5"), "bearings.h4-bearing.body"),
      {"no body named 'h5'", "bodies: carrier, ring, sun, h1, h2, h3, h4"});
}

TEST_CASE("a body without mass and without tooth data is reported as missing its mass",
          "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "{name: carrier, mass: 500, inertia: 60}",
                                       "{name: carrier, inertia: 60}");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "{name: carrier, inertia"),
                                  "bodies.carrier.mass"),
                     {"missing", "positive mass"});
}

// ---- wrong types ----

TEST_CASE("text where a number is expected is reported with the offending text", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "mass: 500", "mass: heavy");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "mass: heavy"), "bodies.carrier.mass"),
      {"expected a positive number", "'heavy'"});
}

TEST_CASE("a list where a map is expected is reported as the wrong type", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "model: {dof_set: helical}", "model: [helical]");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "model:"), "model"),
                     {"expected a map", "a list"});
}

// ---- masses ----

TEST_CASE("a zero mass is rejected as not positive", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "mass: 500", "mass: 0");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "mass: 0"), "bodies.carrier.mass"),
      {"expected a positive number", "got 0"});
}

TEST_CASE("a negative mass is rejected as not positive", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "mass: 500", "mass: -5");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "mass: -5"), "bodies.carrier.mass"),
      {"expected a positive number", "got -5"});
}

// ---- stiffnesses ----

TEST_CASE("a negative mesh stiffness is rejected as not positive", "[cli][input]") {
  TempDir dir;
  const std::string bad =
      replace_once(kBaseline, "hand: right,", "hand: right, stiffness: -1.0e9,");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "stiffness: -1.0e9"), "meshes.h1-h2.stiffness"),
      {"expected a positive number", "got -1.0e9"});
}

TEST_CASE("a zero mesh stiffness is rejected as not positive", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "hand: right,", "hand: right, stiffness: 0,");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "stiffness: 0"), "meshes.h1-h2.stiffness"),
      {"expected a positive number", "got 0"});
}

TEST_CASE("a zero sun-planet stiffness of a stage is rejected as not positive", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "sun_planet: {damping_ratio: 0.05}",
                                       "sun_planet: {stiffness: 0, damping_ratio: 0.05}");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "sun_planet: {stiffness"),
                                  "planetary_stages.ps.sun_planet.stiffness"),
                     {"expected a positive number", "got 0"});
}

TEST_CASE("a negative bearing stiffness is rejected", "[cli][input]") {
  TempDir dir;
  const std::string bad =
      replace_once(kBaseline, "body: carrier, radial: 2.0e9", "body: carrier, radial: -2.0e9");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "radial: -2.0e9"),
                                  "bearings.carrier-bearing.radial"),
                     {"expected a number >= 0", "got -2.0e9"});
}

TEST_CASE("a negative planet bearing stiffness is rejected", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "{radial: 3.0e9", "{radial: -3.0e9");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "radial: -3.0e9"),
                                  "planetary_stages.ps.planet_bearing.radial"),
                     {"expected a number >= 0", "got -3.0e9"});
}

// ---- planetary geometry ----

TEST_CASE("inconsistent tooth counts are reported as differing centre distances", "[cli][input]") {
  TempDir dir;
  // 21 + 2 x 39 = 99; a ring of 100 teeth without profile shift cannot share the planets' centres.
  const std::string bad = replace_once(kBaseline, "ring: 99}", "ring: 100}");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "ring: 100}"), "planetary_stages.ps.teeth"),
      {"inconsistent tooth counts", "centre distance", "differs"});
}

TEST_CASE("planets placed too close together are reported as overlapping", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "bore_diameter: 0.1,",
                                       "bore_diameter: 0.1, angles_deg: [0, 10, 240],");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "angles_deg"),
                                  "planetary_stages.ps.planets.angles_deg"),
                     {"planets 1 and 2 overlap"});
}

TEST_CASE("more planets than fit on the carrier circle are reported as overlapping",
          "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "count: 3,", "count: 7,");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "count: 7"),
                                  "planetary_stages.ps.planets.angles_deg"),
                     {"overlap"});
}

TEST_CASE("planet angles that violate the assembly condition are rejected", "[cli][input]") {
  TempDir dir;
  // (21 + 99) x 125 / 360 = 41.67 is not whole.
  const std::string bad = replace_once(kBaseline, "bore_diameter: 0.1,",
                                       "bore_diameter: 0.1, angles_deg: [0, 125, 240],");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "angles_deg"),
                                  "planetary_stages.ps.planets.angles_deg"),
                     {"planet 2 at 125 deg cannot be assembled", "not a whole number"});
}

TEST_CASE("equally spaced planets that the tooth counts cannot assemble are rejected",
          "[cli][input]") {
  TempDir dir;
  // 20 + 2 x 39 = 98 is consistent, but (20 + 98) / 3 is not whole.
  const std::string bad = replace_once(kBaseline, "teeth: {sun: 21, planet: 39, ring: 99}",
                                       "teeth: {sun: 20, planet: 39, ring: 98}");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "planets: {count: 3"),
                                  "planetary_stages.ps.planets.angles_deg"),
                     {"cannot be assembled", "not a whole number"});
}

// ---- parallel-mesh geometry ----

TEST_CASE("a contact ratio below 1 is rejected", "[cli][input]") {
  TempDir dir;
  // The standard centre distance of h1-h2 is 0.4464 m; pulling the gears apart to 0.455 m leaves
  // a path of contact shorter than one base pitch.
  const std::string bad =
      replace_once(kBaseline, "hand: right,", "hand: right, center_distance: 0.455,");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "center_distance: 0.455"), "meshes.h1-h2.teeth"),
      {"contact ratio", "< 1"});
}

TEST_CASE("a centre distance below the sum of base radii is rejected as impossible",
          "[cli][input]") {
  TempDir dir;
  const std::string bad =
      replace_once(kBaseline, "hand: right,", "hand: right, center_distance: 0.1,");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "center_distance: 0.1"), "meshes.h1-h2.teeth"),
      {"sum of base radii", "cannot mesh"});
}

TEST_CASE("a helical mesh without a hand is reported as missing its hand", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, " hand: right,", "");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "{name: h1-h2"), "meshes.h1-h2.hand"),
      {"missing", "right | left"});
}

TEST_CASE("a helical planetary stage without sun_hand is reported as missing its hand",
          "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "    sun_hand: left\n", "");
  expect_input_error(
      check_case(dir, bad),
      error_prefix(dir / "case.yaml", line_of(bad, "- name: ps"), "planetary_stages.ps.sun_hand"),
      {"missing", "right | left"});
}

// ---- unreadable case files ----

TEST_CASE("a non-existent case path is reported as no such file", "[cli][input]") {
  TempDir dir;
  const std::string missing = dir / "no-such-case.yaml";
  expect_input_error(run_cli({"check", missing, "--quiet"}, dir), error_prefix(missing, 0, ""),
                     {"no such case file"});
}

TEST_CASE("a folder without case.yaml is reported as such", "[cli][input]") {
  TempDir dir;
  const std::string folder = dir / "empty-case";
  std::filesystem::create_directory(folder);
  expect_input_error(run_cli({"check", folder, "--quiet"}, dir), error_prefix(folder, 0, ""),
                     {"no case.yaml"});
}

TEST_CASE("a file that is not valid YAML is reported with the parser's line", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "    sun: sun\n", "    sun: sun: sun\n");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "sun: sun: sun"), ""),
                     {"not valid YAML"});
}

TEST_CASE("a tab in the indentation is reported as invalid YAML at its line", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "    ring: ring\n", "\tring: ring\n");
  expect_input_error(check_case(dir, bad),
                     error_prefix(dir / "case.yaml", line_of(bad, "\tring: ring"), ""),
                     {"not valid YAML", "tab"});
}

TEST_CASE("an invalid case.yaml given by its folder is reported under the file's own path",
          "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, "    sun: sun\n", "    sun: sun: sun\n");
  write_case(dir, bad);
  const std::string file = (dir.path() / "case.yaml").string();
  expect_input_error(run_cli({"check", dir.path().string(), "--quiet"}, dir),
                     error_prefix(file, line_of(bad, "sun: sun: sun"), ""), {"not valid YAML"});
}

TEST_CASE("a YAML file that is not a map of keys is rejected at line 1", "[cli][input]") {
  TempDir dir;
  const std::string file = write_case(dir, "- name: test\n- bodies: []\n");
  expect_input_error(run_cli({"check", file, "--quiet"}, dir), error_prefix(file, 1, ""),
                     {"must be a map of keys"});
}

// ---- --set overrides ----

TEST_CASE("a negative mass given with --set is blamed on the command line", "[cli][input]") {
  TempDir dir;
  expect_input_error(check_case(dir, kBaseline, {"--set", "bodies.sun.mass=-1"}),
                     error_prefix("command line", 0, "bodies.sun.mass"),
                     {"expected a positive number", "--set bodies.sun.mass=-1"});
}

TEST_CASE("a --set to a non-existent list element is rejected", "[cli][input]") {
  TempDir dir;
  expect_input_error(check_case(dir, kBaseline, {"--set", "bodies.moon.mass=1"}),
                     error_prefix("command line", 0, "bodies.moon.mass"),
                     {"--set", "no list element 'moon'"});
}

TEST_CASE("a --set to a list index beyond the end is rejected", "[cli][input]") {
  TempDir dir;
  expect_input_error(check_case(dir, kBaseline, {"--set", "bodies.99.mass=1"}),
                     error_prefix("command line", 0, "bodies.99.mass"),
                     {"--set", "no list element '99'"});
}

TEST_CASE("a --set without a value is rejected", "[cli][input]") {
  TempDir dir;
  expect_input_error(check_case(dir, kBaseline, {"--set", "bodies.sun.mass"}),
                     error_prefix("command line", 0, "bodies.sun.mass"),
                     {"--set expects dotted.key=value"});
}

TEST_CASE("an error caused by a --set value inside a map names the override", "[cli][input]") {
  TempDir dir;
  // The file's teeth are consistent (ring: 99); only the override makes them inconsistent, so
  // the message must point at the override as well as at the file's teeth line.
  const CliResult r = check_case(dir, kBaseline, {"--set", "planetary_stages.ps.teeth.ring=100"});
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("inconsistent tooth counts"));
  CHECK_THAT(r.err, Contains("(after --set planetary_stages.ps.teeth.ring=100)"));
}

TEST_CASE("a --set of a key in a map the case leaves out is accepted and not called 'not a map'",
          "[cli][input]") {
  TempDir dir;
  // bodies.sun has no runout map; the documented key bodies.<name>.runout.amplitude is valid.
  const CliResult r = check_case(dir, kBaseline, {"--set", "bodies.sun.runout.amplitude=1e-5"});
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, !Contains("is not a map"));
}

TEST_CASE("a --set replaces one value of a per-planet list, not a whole list element",
          "[cli][input]") {
  TempDir dir;
  const std::string file = write_case(dir, kBaseline);
  const std::string out = dir / "out";
  const CliResult r = run_cli({"static", file, "-o", out, "--quiet", "--set",
                               "planetary_stages.ps.sun_planet.error=[0, 0, 0]", "--set",
                               "planetary_stages.ps.sun_planet.error.1=2.0e-5"},
                              dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(read_text(out + "/summary.json"));
  for (const auto& m : j["model"]["meshes"]) {
    const std::string name = m["name"];
    if (name.rfind("sun-planet", 0) == 0) {
      INFO(name);
      CHECK(m["error_m"].get<double>() == (name == "sun-planet2" ? 2.0e-5 : 0.0));
    }
  }
  expect_input_error(
      check_case(dir, kBaseline, {"--set", "planetary_stages.ps.planets.position_errors.0=1"}),
      error_prefix("command line", 0, "planetary_stages.ps.planets.position_errors.0"),
      {"not a whole list element"});
}

// ---- commands that need parts of the case ----

TEST_CASE("run on a case without an analyses block is rejected", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, kAnalysesBlock, "");
  const std::string file = write_case(dir, bad);
  expect_input_error(run_cli({"run", file, "-o", dir / "out", "--quiet"}, dir),
                     error_prefix(file, 0, "analyses"), {"asks for no analysis"});
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out" / "summary.json"));
}

TEST_CASE("static on a case without loads is rejected", "[cli][input]") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, kLoadsBlock, "");
  const std::string file = write_case(dir, bad);
  expect_input_error(run_cli({"static", file, "-o", dir / "out", "--quiet"}, dir),
                     error_prefix(file, 0, "loads"), {"loads.input", "loads.output"});
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out" / "summary.json"));
}

TEST_CASE("an unknown command-line option exits with code 2", "[cli][input]") {
  TempDir dir;
  const CliResult r = run_cli({"check", write_case(dir, kBaseline), "--no-such-option"}, dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK_FALSE(r.err.empty());
}

// ---- no summary.json after bad input ----

TEST_CASE("bad input leaves no summary.json in a fresh output folder", "[cli][input]") {
  TempDir dir;
  const std::string out = dir / "out";
  const CliResult r = run_cli(
      {"static", write_case(dir, kBaseline), "-o", out, "--quiet", "--set", "bodies.sun.mass=-1"},
      dir);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(std::filesystem::path(out) / "summary.json"));
}

TEST_CASE("run without analyses removes the summary.json of a previous good run", "[cli][input]") {
  TempDir dir;
  const std::string out = dir / "out";
  const std::filesystem::path summary = std::filesystem::path(out) / "summary.json";
  const CliResult good = run_cli({"modal", write_case(dir, kBaseline), "-o", out, "--quiet"}, dir);
  INFO("good run stderr: " << good.err);
  REQUIRE(good.exit_code == 0);
  REQUIRE(std::filesystem::exists(summary));

  const std::string file = write_case(dir, replace_once(kBaseline, kAnalysesBlock, ""));
  const CliResult bad = run_cli({"run", file, "-o", out, "--quiet"}, dir);
  INFO("bad run stderr: " << bad.err);
  CHECK(bad.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(summary));
}

TEST_CASE("bad input found while reading the case removes the summary.json of a previous run",
          "[cli][input]") {
  TempDir dir;
  const std::string out = dir / "out";
  const std::filesystem::path summary = std::filesystem::path(out) / "summary.json";
  const std::string file = write_case(dir, kBaseline);
  const CliResult good = run_cli({"modal", file, "-o", out, "--quiet"}, dir);
  INFO("good run stderr: " << good.err);
  REQUIRE(good.exit_code == 0);
  REQUIRE(std::filesystem::exists(summary));

  // summary.json means "this run finished"; a stale one must not survive a failed run.
  const CliResult bad =
      run_cli({"modal", file, "-o", out, "--quiet", "--set", "bodies.sun.mass=-1"}, dir);
  INFO("bad run stderr: " << bad.err);
  CHECK(bad.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(summary));
}
