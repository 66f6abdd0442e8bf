#include "analyses/interference.hpp"

#include <algorithm>
#include <cmath>

#include "analyses/modal_analysis.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"

namespace hygear {

ModeNodalClass mode_nodal_class(const ModeGroup& g, int planets) {
  ModeNodalClass c;
  if (g.ring_harmonic >= 0 && g.ring_share >= kRingShareMin) {
    c.nodal_diameter = g.ring_harmonic;
    if (g.type == "other") {
      c.basis = "ring harmonic, mixed mode";
    } else {
      c.basis = "ring harmonic";
      c.residues = {folded_residue(g.ring_harmonic, planets)};
    }
    return c;
  }
  c.residues = type_residues(g.type, planets);
  c.basis = c.residues.empty() ? "none" : "mode type";
  return c;
}

double ring_class_share(const ModeGroup& g, int residue, int planets) {
  if (g.ring_harmonic < 0 || g.ring_share < kRingShareMin || residue < 0) return NAN;
  double sum = 0;
  for (std::size_t n = 0; n < g.ring_harmonic_shares.size(); ++n)
    if (folded_residue(static_cast<long>(n), planets) == residue) sum += g.ring_harmonic_shares[n];
  return sum;
}

bool phasing_allows(const ModeNodalClass& c, int residue) {
  return residue < 0 || c.residues.empty() ||
         std::find(c.residues.begin(), c.residues.end(), residue) != c.residues.end();
}

std::vector<int> nodal_diameters_in_class(int residue, int planets, int max_n) {
  std::vector<int> out;
  for (int n = 0; n <= max_n; ++n)
    if (folded_residue(n, planets) == residue) out.push_back(n);
  return out;
}

namespace {

nlohmann::json optional_int(int v) {
  return v >= 0 ? nlohmann::json(v) : nlohmann::json();
}

std::string residue_text(const std::vector<int>& residues) {
  std::string s;
  for (int r : residues) s += (s.empty() ? "" : ";") + std::to_string(r);
  return s;
}

}  // namespace

nlohmann::json run_interference_analysis(const GearSystem& system,
                                         const std::vector<ModeGroup>& groups,
                                         const std::vector<ExcitationOrder>& orders,
                                         double case_rpm, double band_start_rpm,
                                         double band_stop_rpm, const std::string& out_dir) {
  const Model& model = system.model();
  if (model.stages.empty()) return nullptr;
  // The classified stage (mode_classification: the first) and its planet-mesh harmonics.
  const PlanetaryStage& st = model.stages[0];
  const int planets = static_cast<int>(st.planets.size());
  const int zs = model.bodies[st.sun].teeth, zr = model.bodies[st.ring].teeth;
  std::vector<const ExcitationOrder*> lines;
  for (const ExcitationOrder& o : orders)
    if (o.kind == "mesh" && o.stage == 0) lines.push_back(&o);
  if (lines.empty()) return nullptr;

  struct Row {
    const ModeGroup* group;
    ModeNodalClass cls;
  };
  std::vector<Row> modes;
  int max_n = planets;
  for (const ModeGroup& g : groups)
    if (g.frequency_hz > 1e-3) {
      modes.push_back({&g, mode_nodal_class(g, planets)});
      max_n = std::max(max_n, modes.back().cls.nodal_diameter);
    }

  auto mode_json = [](const Row& m) {
    return nlohmann::json{{"mode", m.group->modes.front() + 1},
                          {"multiplicity", m.group->modes.size()},
                          {"frequency_hz", m.group->frequency_hz},
                          {"type", m.group->type},
                          {"nodal_diameter", optional_int(m.cls.nodal_diameter)},
                          {"residues", m.cls.residues},
                          {"basis", m.cls.basis},
                          {"ring_harmonic_share", m.group->ring_harmonic_share},
                          {"ring_share", m.group->ring_share}};
  };

  // interference.csv: a row per mode group, two columns per harmonic.
  std::vector<std::string> header = {
      "mode",         "type",         "basis",          "residue",
      "frequency_hz", "multiplicity", "nodal_diameter", "ring_harmonic_share",
      "ring_share"};
  for (const ExcitationOrder* o : lines) {
    const std::string x = "x" + std::to_string(o->harmonic);
    header.push_back(x + "_excitable");
    header.push_back(x + "_separation");
    header.push_back(x + "_ring_class_share");
  }
  output::CsvWriter csv(out_dir + "/interference.csv", header);
  nlohmann::json mode_list = nlohmann::json::array();
  for (const Row& m : modes) {
    std::vector<double> values = {
        m.group->frequency_hz, static_cast<double>(m.group->modes.size()),
        m.cls.nodal_diameter >= 0 ? static_cast<double>(m.cls.nodal_diameter) : NAN,
        m.group->ring_harmonic_share, m.group->ring_share};
    for (const ExcitationOrder* o : lines) {
      values.push_back(phasing_allows(m.cls, o->residue) ? 1.0 : 0.0);
      values.push_back(m.group->frequency_hz / o->frequency_hz(case_rpm) - 1);
      values.push_back(ring_class_share(*m.group, o->residue, planets));
    }
    csv.row({std::to_string(m.group->modes.front() + 1), m.group->type, m.cls.basis,
             residue_text(m.cls.residues)},
            values);
    mode_list.push_back(mode_json(m));
  }
  csv.close();

  nlohmann::json line_list = nlohmann::json::array();
  for (const ExcitationOrder* o : lines)
    line_list.push_back(
        {{"order", o->label()},
         {"harmonic", o->harmonic},
         {"hz_per_input_rpm", o->harmonic * o->hz_per_rpm},
         {"frequency_hz", output::json_number(o->frequency_hz(case_rpm))},
         {"band_hz", {o->frequency_hz(band_start_rpm), o->frequency_hz(band_stop_rpm)}},
         {"l_zs_mod_N", optional_int(zs > 0 ? int((long(o->harmonic) * zs) % planets) : -1)},
         {"l_zr_mod_N", optional_int(zr > 0 ? int((long(o->harmonic) * zr) % planets) : -1)},
         {"residue", optional_int(o->residue)},
         {"nodal_diameters",
          o->residue >= 0 ? nlohmann::json(nodal_diameters_in_class(o->residue, planets, max_n))
                          : nlohmann::json()}});

  // Coincidences: within kNearResonance of a harmonic at the case's speed and not ruled out;
  // the pairs the rule rules out are listed beside them.
  nlohmann::json coincidences = nlohmann::json::array(), ruled_out = nlohmann::json::array();
  if (case_rpm > 0)
    for (const NearResonance& n : near_resonances(groups, orders, case_rpm, kNearResonance)) {
      if (n.order->stage != 0 || n.mode->frequency_hz <= 1e-3) continue;
      const auto m =
          std::find_if(modes.begin(), modes.end(), [&](const Row& r) { return r.group == n.mode; });
      nlohmann::json j = mode_json(*m);
      j["order"] = n.order->label();
      j["harmonic"] = n.order->harmonic;
      j["excitation_hz"] = n.excitation_hz;
      j["separation_percent"] = 100 * n.separation;
      j["ring_class_share"] =
          output::json_number(ring_class_share(*n.mode, n.order->residue, planets));
      (phasing_allows(m->cls, n.order->residue) ? coincidences : ruled_out).push_back(j);
    }

  return {{"stage", st.name},
          {"planets", planets},
          {"sun_teeth", zs},
          {"ring_teeth", zr},
          {"phasing_rule_applies", lines.front()->residue >= 0},
          {"rule",
           "planet-mesh harmonic l excites nodal diameter n iff l z +- n = 0 (mod N): residue "
           "class r = |l z_s mod N| folded to 0..N/2 (z_s + z_r = 0 mod N, so z_r gives the "
           "same class); rotational = class 0, translational = class 1, planet = classes 2..N/2"},
          {"references",
           {"Parker 2000, J. Sound Vib. 236:561", "Wu & Parker 2008, J. Appl. Mech. 75:031014",
            "Parker & Wu 2010, J. Sound Vib. 329:2265"}},
          {"case_speed_rpm", output::json_number(case_rpm)},
          {"speed_band_rpm", {band_start_rpm, band_stop_rpm}},
          {"tolerance", kNearResonance},
          {"fe_ring", !model.flexible_rings.empty()},
          {"max_nodal_diameter", max_n},
          {"modes", mode_list},
          {"excitation_lines", line_list},
          {"coincidences", coincidences},
          {"ruled_out", ruled_out},
          {"table", "interference.csv"}};
}

}  // namespace hygear
