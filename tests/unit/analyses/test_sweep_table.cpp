// The sweep table: which numbers of a point's summary.json become columns, and how text cells
// with commas survive the CSV.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "analyses/sweep_table.hpp"
#include "output/csv_writer.hpp"

using namespace hygear;

TEST_CASE("headline results: numbers of static/modal/dynamic by dotted key", "[sweep]") {
  const nlohmann::json s = nlohmann::json::parse(R"({
    "case": "x", "model": {"dofs": 36},
    "static": {"load_sharing": {"system": 1.04}, "solver": "cholmod",
               "planet_forces_N": {"sun_planet": [1, 2, 3]}},
    "modal": {"frequencies_hz": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]},
    "dynamic": {"dynamic_load_factor": {"h3-h4": 1.2}, "interrupted": false, "steps": 64}})");
  const auto r = headline_results(s);
  CHECK(r.at("static.load_sharing.system") == 1.04);
  CHECK(r.at("static.planet_forces_N.sun_planet.1") == 1);
  CHECK(r.at("static.planet_forces_N.sun_planet.3") == 3);
  CHECK(r.at("dynamic.dynamic_load_factor.h3-h4") == 1.2);
  CHECK(r.at("dynamic.steps") == 64);
  CHECK(r.count("model.dofs") == 0);              // the model is not a result
  CHECK(r.count("static.solver") == 0);           // text is left out
  CHECK(r.count("dynamic.interrupted") == 0);     // so are flags
  CHECK(r.count("modal.frequencies_hz.1") == 0);  // 17 entries: longer than 16, left out
}

TEST_CASE("a text cell with commas or quotes is quoted (RFC 4180)", "[sweep][csv]") {
  CHECK(output::quote_cell("plain") == "plain");
  CHECK(output::quote_cell("a, b") == "\"a, b\"");
  CHECK(output::quote_cell("say \"x\"") == "\"say \"\"x\"\"\"");
}
