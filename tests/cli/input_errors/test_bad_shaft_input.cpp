// Bad FE-shaft and bearing-position input through the real hygear binary (issue 11): exit 2 and
// one line naming the file, the line and the key.
#include <catch2/catch.hpp>

#include <string>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

const char* kBaseline = R"(name: shaft
model: {dof_set: full}
bodies:
  - {name: ground, fixed: true}
  - {name: wheel, mass: 50, inertia: 2}
shafts:
  - name: s
    outer_diameter: 0.1
    stations:
      - {at: 0.0, body: ground}
      - {at: 0.5, name: disc, mass: 10}
      - {at: 1.0, body: wheel}
bearings:
  - {name: b1, shaft: s, at: 0.7, radial: 1.0e9}
)";

CliResult check(const TempDir& dir, const std::string& text) {
  const std::string file = dir / "case.yaml";
  write_text(file, text);
  return run_cli({"check", file, "--quiet"}, dir);
}

// Replaces from by to in the baseline; the error is expected on the line holding marker (by
// default the first line of to).
void expect(const std::string& from, const std::string& to, const std::string& key,
            const std::vector<std::string>& words, std::string marker = "") {
  TempDir dir;
  const std::string bad = replace_once(kBaseline, from, to);
  if (marker.empty()) marker = to.substr(0, to.find('\n'));
  expect_input_error(check(dir, bad), error_prefix(dir / "case.yaml", line_of(bad, marker), key),
                     words);
}

}  // namespace

TEST_CASE("the FE shaft baseline passes check", "[cli][input][shafts]") {
  TempDir dir;
  const CliResult r = check(dir, kBaseline);
  CHECK(r.exit_code == 0);
}

TEST_CASE("bad FE shafts name the file, the line and the key", "[cli][input][shafts]") {
  SECTION("stations out of order") {
    expect("{at: 0.5, name: disc", "{at: 1.5, name: disc", "shafts.s.stations.2.at",
           {"increasing axial position"}, "{at: 1.0, body: wheel}");
  }
  SECTION("a tube thicker than the shaft") {
    expect("    outer_diameter: 0.1\n", "    outer_diameter: 0.1\n    inner_diameter: 0.2\n",
           "shafts.s.inner_diameter", {"smaller than outer_diameter"}, "inner_diameter");
  }
  SECTION("a body station with a mass of its own") {
    expect("{at: 0.5, name: disc, mass: 10}", "{at: 0.5, body: wheel, mass: 10}",
           "shafts.s.stations.1.mass", {"takes its mass from the body"});
  }
  SECTION("sections that stop short of the last station") {
    expect("    outer_diameter: 0.1\n", "    sections: [{to: 0.8, outer_diameter: 0.1}]\n",
           "shafts.s.sections", {"last section must end at the last station"});
  }
  SECTION("zero elements") {
    expect("    outer_diameter: 0.1\n", "    elements: 0\n    outer_diameter: 0.1\n",
           "shafts.s.elements", {"whole number"});
  }
  SECTION("a station named as a body") {
    expect("name: disc, mass: 10", "name: wheel, mass: 10", "shafts.s.stations.wheel.name",
           {"already the name of a body"});
  }
  SECTION("the two-body form's keys on an FE shaft") {
    expect("    outer_diameter: 0.1\n", "    bodies: [ground, wheel]\n    outer_diameter: 0.1\n",
           "shafts.s.bodies", {"takes no 'bodies'"});
  }
  SECTION("a massless FE shaft") {
    expect("    outer_diameter: 0.1\n", "    density: 0\n    outer_diameter: 0.1\n",
           "shafts.s.density", {"positive"});
  }
}

TEST_CASE("bad bearing positions name the file, the line and the key", "[cli][input][shafts]") {
  SECTION("beyond the shaft's ends") {
    expect("at: 0.7, radial", "at: 1.7, radial", "bearings.b1.at", {"outside shaft 's'"});
  }
  SECTION("an unknown shaft, with the FE shafts listed") {
    expect("shaft: s, at", "shaft: q, at", "bearings.b1.shaft", {"'q'", "FE shafts: s"});
  }
  SECTION("both a body and a shaft position") {
    expect("at: 0.7, radial", "at: 0.7, body: wheel, radial", "bearings.b1.body", {"not both"});
  }
  SECTION("a shaft without a position") {
    expect("shaft: s, at: 0.7, radial", "shaft: s, radial", "bearings.b1.at", {"missing"});
  }
}
