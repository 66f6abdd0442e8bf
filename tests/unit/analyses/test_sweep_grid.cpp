// Sweep grids: range and list specs, the Cartesian order (first parameter slowest) and the
// input errors a user sees for a malformed --param.
#include <catch2/catch.hpp>

#include "analyses/sweep_grid.hpp"
#include "core/errors.hpp"

using namespace hygear;

TEST_CASE("a range spec gives count evenly spaced values with both ends", "[sweep]") {
  const SweepParameter p = parse_sweep_parameter("meshes.h3-h4.position_angle_deg=-20:340:19");
  CHECK(p.key == "meshes.h3-h4.position_angle_deg");
  REQUIRE(p.values.size() == 19);
  CHECK(p.values.front() == "-20");
  CHECK(p.values[1] == "0");  // no "-0" and no 1e-15 residue
  CHECK(p.values[10] == "180");
  CHECK(p.values.back() == "340");
  const SweepParameter q = parse_sweep_parameter("a.b=0:0.3:4");
  CHECK(q.values == std::vector<std::string>{"0", "0.1", "0.2", "0.3"});
  CHECK(parse_sweep_parameter("a.b=5:5:1").values == std::vector<std::string>{"5"});
}

TEST_CASE("a list spec keeps its values, words included", "[sweep]") {
  const SweepParameter p =
      parse_sweep_parameter("analyses.transient.solver= cholmod, klu ,umfpack");
  CHECK(p.values == std::vector<std::string>{"cholmod", "klu", "umfpack"});
  CHECK(parse_sweep_parameter("x=1e-5").values == std::vector<std::string>{"1e-5"});
}

TEST_CASE("the grid is the Cartesian product with the first parameter slowest", "[sweep]") {
  const std::vector<SweepParameter> ps{parse_sweep_parameter("a=1,2"),
                                       parse_sweep_parameter("b=10:30:3")};
  const std::vector<SweepPoint> g = sweep_grid(ps);
  REQUIRE(g.size() == 6);
  CHECK(g[0].values == std::vector<std::string>{"1", "10"});
  CHECK(g[1].values == std::vector<std::string>{"1", "20"});
  CHECK(g[3].values == std::vector<std::string>{"2", "10"});
  CHECK(g[5].values == std::vector<std::string>{"2", "30"});
  CHECK(g[5].index == 5);
  CHECK(g[5].id() == "p0005");
  CHECK(point_overrides(ps, g[4]) == std::vector<std::string>{"a=2", "b=20"});
}

TEST_CASE("malformed --param specs are input errors naming the spec", "[sweep]") {
  for (const char* bad :
       {"novalue", "=1,2", "a.b=", "a.b=1:2", "a.b=1:2:0", "a.b=1:2:2.5", "a.b=x:2:3", "a.b=1:2:1",
        "a.b=1,,2", "a.b=[1,2]", "a..b=1", "a.b=1:2:3,4"}) {
    INFO(bad);
    try {
      parse_sweep_parameter(bad);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.key() == "--param");
      CHECK(std::string(e.what()).find(std::string("'") + bad + "'") != std::string::npos);
    }
  }
}

TEST_CASE("a key swept twice and an oversized grid are rejected", "[sweep]") {
  CHECK_THROWS_AS(sweep_grid({parse_sweep_parameter("a=1,2"), parse_sweep_parameter("a=3")}),
                  InputError);
  CHECK_THROWS_AS(
      sweep_grid({parse_sweep_parameter("a=0:1:1000"), parse_sweep_parameter("b=0:1:1000")}),
      InputError);
}
