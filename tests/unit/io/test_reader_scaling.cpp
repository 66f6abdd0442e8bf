// The case reader scales linearly with the size of the case (issue 8, item 8): 100 000 bodies
// joined by 99 999 shafts are read, every name looked up, within the ctest timeout set for this
// folder in tests/CMakeLists.txt (linear reading takes about 15 s; the former quadratic name
// look-ups took 90 s or more). Timings are in tests/benchmarks/bench_reader.sh, not here.
#include <catch2/catch.hpp>

#include <string>

#include "core/errors.hpp"
#include "io/case_reader.hpp"

using namespace hygear;

namespace {

constexpr int kBodies = 100000;

/// A torsional chain b0 - b1 - ... of n bodies with shafts s1 ... and one bearing; extra YAML
/// is appended to the shafts list.
std::string chain_case(int n, const std::string& extra_shaft = "") {
  std::string yaml = "name: chain\nmodel: {dof_set: torsional}\nbodies:\n";
  for (int i = 0; i < n; ++i)
    yaml += "  - {name: b" + std::to_string(i) + ", mass: 1.0, inertia: 0.5}\n";
  yaml += "shafts:\n";
  for (int i = 1; i < n; ++i)
    yaml += "  - {name: s" + std::to_string(i) + ", bodies: [b" + std::to_string(i - 1) + ", b" +
            std::to_string(i) + "], torsion: 1.0e6}\n";
  yaml += extra_shaft;
  yaml += "bearings:\n  - {name: support, body: b0, torsion: 1.0e6}\n";
  return yaml;
}

}  // namespace

TEST_CASE("100 000 bodies and shafts are read, every name resolved", "[io][scaling]") {
  const io::Case c = io::read_case_text(chain_case(kBodies), "chain.yaml");
  REQUIRE(c.model.bodies.size() == kBodies);
  REQUIRE(c.model.shafts.size() == kBodies - 1);
  CHECK(c.model.bodies.back().name == "b" + std::to_string(kBodies - 1));
  const Shaft& last = c.model.shafts.back();
  CHECK(last.body_a == kBodies - 2);
  CHECK(last.body_b == kBodies - 1);
  CHECK(c.model.bearings.at(0).body == 0);
}

TEST_CASE("a duplicate name is found by the hashed look-up", "[io]") {
  const int n = 1000;
  const std::string dup = "  - {name: s7, bodies: [b1, b2], torsion: 1.0e6}\n";
  try {
    io::read_case_text(chain_case(n, dup), "chain.yaml");
    FAIL("the duplicate shaft name was accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == "shafts.s7.name");
    CHECK(e.line() == 2 * n + 4);
    CHECK_THAT(e.what(), Catch::Contains("duplicate shaft name 's7'"));
  }
}
