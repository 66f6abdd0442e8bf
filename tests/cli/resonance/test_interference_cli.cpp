// `hygear campbell` writes the interference diagram beside the Campbell diagram:
// interference.csv (a row per elastic mode group) and summary.json "interference" (modes,
// planet-mesh excitation lines, coincidences), for the lumped 1.5 MW case and with its FE ring,
// whose modes get the ring's nodal diameters.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli/input_errors/cli_helpers.hpp"

using namespace hygear_cli_test;

namespace {

const std::string kCase = std::string(HYGEAR_SOURCE_DIR) + "/cases/wtg-1.5mw";

nlohmann::json campbell(const TempDir& dir, const std::string& out,
                        const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"campbell", kCase, "--speed-rpm", "0:20:21", "-o", out, "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliResult r = run_cli(args, dir);
  INFO(r.command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(read_text(out + "/summary.json"));
}

// A named column's cells below the header.
std::vector<std::string> cells(const std::vector<std::vector<std::string>>& rows,
                               const std::string& name) {
  const std::size_t c = column(rows.at(0), name);
  std::vector<std::string> out;
  for (std::size_t r = 1; r < rows.size(); ++r) out.push_back(rows[r].at(c));
  return out;
}

// The literal rule: harmonic l of N planets with z ring teeth excites n iff l z +- n = 0 mod N.
bool excites(int l, int z, int planets, int n) {
  return (l * z + n) % planets == 0 || ((l * z - n) % planets + planets) % planets == 0;
}

}  // namespace

TEST_CASE("campbell writes the interference diagram of the lumped case", "[cli][interference]") {
  TempDir dir;
  const std::string out = dir / "lumped";
  const nlohmann::json j = campbell(dir, out, {});
  REQUIRE(j.contains("campbell"));  // unchanged beside it
  REQUIRE(j.contains("interference"));
  const auto& f = j["interference"];
  CHECK(f["stage"] == "ps");
  CHECK(f["planets"] == 3);
  CHECK(f["sun_teeth"] == 21);
  CHECK(f["ring_teeth"] == 99);
  CHECK(f["fe_ring"] == false);
  CHECK(f["phasing_rule_applies"] == true);

  // Three planet-mesh harmonics; 21 l = 99 l = 0 (mod 3): class 0, n = 0, 3, 6, ...
  REQUIRE(f["excitation_lines"].size() == 3);
  const double rated = j["model"]["input"]["speed_rpm"];
  for (const auto& line : f["excitation_lines"]) {
    const int l = line["harmonic"];
    INFO("harmonic " << l);
    CHECK(line["residue"] == 0);
    CHECK(line["l_zs_mod_N"] == 0);
    CHECK(line["l_zr_mod_N"] == 0);
    CHECK(line["frequency_hz"].get<double>() ==
          Approx(line["hz_per_input_rpm"].get<double>() * rated).epsilon(1e-12));
    CHECK(line["band_hz"][0].get<double>() == 0.0);
    CHECK(line["band_hz"][1].get<double>() ==
          Approx(line["hz_per_input_rpm"].get<double>() * 20).epsilon(1e-12));
    CHECK(line["nodal_diameters"].front() == 0);
    CHECK(line["nodal_diameters"][1] == 3);
  }
  // ps x1: 99 teeth per carrier revolution (the carrier is this case's input).
  const double carrier = j["model"]["planetary_stages"][0]["carrier_speed_rpm"];
  CHECK(f["excitation_lines"][0]["frequency_hz"].get<double>() ==
        Approx(99 * carrier / 60).epsilon(1e-12));

  // interference.csv: the Campbell diagram's mode groups, in its order.
  const auto rows = csv_rows(read_text(out + "/interference.csv"));
  REQUIRE(rows.size() == j["campbell"]["mode_groups"].get<std::size_t>() + 1);
  REQUIRE(f["modes"].size() + 1 == rows.size());
  const std::vector<std::string> freq = cells(rows, "frequency_hz");
  const std::vector<std::string> type = cells(rows, "type");
  const std::vector<std::string> excitable = cells(rows, "x1_excitable");
  const std::vector<std::string> sep = cells(rows, "x2_separation");
  const double f2 = f["excitation_lines"][1]["frequency_hz"];
  for (std::size_t k = 0; k < f["modes"].size(); ++k) {
    const auto& m = f["modes"][k];
    INFO("mode group " << k + 1 << " " << m["type"]);
    CHECK(std::stod(freq[k]) == Approx(m["frequency_hz"].get<double>()).epsilon(1e-9));
    CHECK(type[k] == m["type"]);
    CHECK(m["nodal_diameter"].is_null());  // no FE ring
    CHECK(std::stod(sep[k]) == Approx(m["frequency_hz"].get<double>() / f2 - 1).epsilon(1e-8));
    // The lumped classes: by the type, rotational = class 0; "other" modes have none.
    if (m["type"] == "other") {
      CHECK(m["basis"] == "none");
      CHECK(m["residues"].empty());
    } else if (m["type"] == "rotational") {
      CHECK(m["basis"] == "mode type");
      CHECK(m["residues"] == nlohmann::json::array({0}));
    }
    // Class 0 is excited: only a translational (class 1) mode is ruled out.
    CHECK((excitable[k] == "1") == (m["type"] != "translational"));
  }

  // The coincidences: the planet-mesh near resonances of campbell (all excitable here).
  std::vector<std::string> expected;
  for (const auto& n : j["campbell"]["near_resonances"])
    if (n["excitation"].get<std::string>().rfind("ps planet", 0) == 0)
      expected.push_back(n["excitation"].get<std::string>() + " " + n["frequency_hz"].dump());
  std::vector<std::string> got;
  for (const auto& c : f["coincidences"]) {
    CHECK(std::abs(c["separation_percent"].get<double>()) <= 5.0);
    got.push_back(c["order"].get<std::string>() + " " + c["frequency_hz"].dump());
  }
  CHECK(got == expected);
  REQUIRE(got.size() == 2);  // 27.41 Hz at ps x1 (+1.9 %), 55.32 Hz at ps x2 (+2.8 %)
  CHECK(f["coincidences"][0]["frequency_hz"].get<double>() == Approx(27.41).margin(0.01));
  CHECK(f["ruled_out"].empty());
}

TEST_CASE("with the FE ring the modes sit at the ring's nodal diameters", "[cli][interference]") {
  TempDir dir;
  const std::string out = dir / "fe";
  const nlohmann::json j = campbell(dir, out, {"--ring", "fe"});
  const auto& f = j["interference"];
  CHECK(f["fe_ring"] == true);
  const int max_n = f["max_nodal_diameter"];
  CHECK(max_n > 10);
  for (const auto& line : f["excitation_lines"]) {
    const int l = line["harmonic"];
    std::vector<int> expected;
    for (int n = 0; n <= max_n; ++n)
      if (excites(l, 99, 3, n)) expected.push_back(n);
    CHECK(line["nodal_diameters"].get<std::vector<int>>() == expected);
  }
  int placed = 0, ring_modes = 0;
  const auto rows = csv_rows(read_text(out + "/interference.csv"));
  const std::vector<std::string> nd = cells(rows, "nodal_diameter");
  const std::vector<std::string> share = cells(rows, "x1_ring_class_share");
  const std::vector<std::string> excitable = cells(rows, "x3_excitable");
  for (std::size_t k = 0; k < f["modes"].size(); ++k) {
    const auto& m = f["modes"][k];
    INFO("mode group " << k + 1 << " at " << m["frequency_hz"] << " Hz " << m["type"]);
    if (m["ring_share"].get<double>() < 1e-6) {
      CHECK(nd[k] == "nan");
      continue;
    }
    ++placed;
    const int n = m["nodal_diameter"];
    CHECK(std::stoi(nd[k]) == n);
    CHECK(std::stod(share[k]) >= 0);
    CHECK(std::stod(share[k]) <= 1 + 1e-12);
    if (m["type"] == "ring") {  // one class: ruled out unless n = 0 (mod 3)
      ++ring_modes;
      CHECK(m["residues"] == nlohmann::json::array({n % 3 == 0 ? 0 : 1}));
      CHECK((excitable[k] == "1") == (n % 3 == 0));
    }
  }
  CHECK(placed > 400);
  CHECK(ring_modes > 100);
  for (const auto& c : f["coincidences"]) {
    CHECK(std::abs(c["separation_percent"].get<double>()) <= 5.0);
    if (c["type"] == "ring") CHECK(c["nodal_diameter"].get<int>() % 3 == 0);
  }
  for (const auto& c : f["ruled_out"]) CHECK(c["nodal_diameter"].get<int>() % 3 != 0);
}
