#include "analyses/campbell.hpp"

#include <cmath>

#include "analyses/excitation_orders.hpp"
#include "analyses/interference.hpp"
#include "analyses/modal_analysis.hpp"
#include "analyses/sweep_grid.hpp"
#include "core/errors.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"

namespace hygear {

namespace {

/// "h1-h2 mesh x1" -> "h1-h2_mesh_x1": a column name without spaces.
std::string column(std::string s) {
  for (char& c : s)
    if (c == ' ' || c == ',') c = '_';
  return s;
}

}  // namespace

SpeedRange parse_speed_range(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_range(text, option);
  auto fail = [&](const std::string& what) {
    throw InputError("command line", 0, option, "'" + text + "': " + what);
  };
  if (v.size() < 2) fail("give at least 2 speeds (START:STOP:COUNT, e.g. 0:2000:201)");
  if (v.front() < 0) fail("the input speed starts at 0 rpm or above");
  if (!(v.back() > v.front())) fail("STOP must be larger than START");
  return {v.front(), v.back(), static_cast<int>(v.size())};
}

CampbellResult run_campbell_analysis(const GearSystem& system, const ModalSettings& settings,
                                     const SpeedRange& speeds, const std::string& out_dir) {
  const Model& model = system.model();
  const std::vector<ExcitationOrder> orders = excitation_orders(system);
  if (orders.empty())
    throw InputError(model.source_file, 0, "loads.input",
                     "a Campbell diagram needs the input body (loads.input) and a train that "
                     "moves as one mechanism: no excitation order to draw");
  const ModalResult r = compute_modes(system, Configuration::initial(model), settings);
  std::vector<const ModeGroup*> modes;  // elastic mode groups (rigid-body modes left out)
  for (const ModeGroup& g : r.groups)
    if (g.frequency_hz > 1e-3) modes.push_back(&g);

  // Speed against each mode group and each order line.
  std::vector<std::string> header = {"input_speed_rpm"};
  for (std::size_t k = 0; k < modes.size(); ++k)
    header.push_back("mode" + std::to_string(modes[k]->modes.front() + 1) + "_" + modes[k]->type +
                     "_hz");
  for (const ExcitationOrder& o : orders) header.push_back(column(o.label()) + "_hz");
  output::CsvWriter csv(out_dir + "/campbell.csv", header);
  std::vector<double> row;
  for (int i = 0; i < speeds.count; ++i) {
    const double n =
        i + 1 == speeds.count
            ? speeds.stop_rpm
            : speeds.start_rpm + (speeds.stop_rpm - speeds.start_rpm) * i / (speeds.count - 1);
    row.assign(1, n);
    for (const ModeGroup* g : modes) row.push_back(g->frequency_hz);
    for (const ExcitationOrder& o : orders) row.push_back(o.frequency_hz(n));
    csv.row(row);
  }
  csv.close();

  // Crossings: f_mode = h f_order(n), exact since the modes do not move with speed.
  const double rated =
      model.loads.input && model.loads.input->speed_rpm > 0 ? model.loads.input->speed_rpm : NAN;
  output::CsvWriter table(out_dir + "/campbell_crossings.csv",
                          {"order", "kind", "harmonic", "mode", "type", "frequency_hz", "speed_rpm",
                           "speed_per_case_speed", "excitable"});
  nlohmann::json crossings = nlohmann::json::array();
  for (const ExcitationOrder& o : orders)
    for (const ModeGroup* g : modes) {
      const double n = g->frequency_hz / (o.harmonic * o.hz_per_rpm);
      if (n < speeds.start_rpm || n > speeds.stop_rpm) continue;
      const bool excitable = o.can_excite(g->type);
      table.row({o.label(), o.kind, std::to_string(o.harmonic),
                 std::to_string(g->modes.front() + 1), g->type},
                {g->frequency_hz, n, n / rated, excitable ? 1.0 : 0.0});
      crossings.push_back({{"order", o.label()},
                           {"mode", g->modes.front() + 1},
                           {"type", g->type},
                           {"frequency_hz", g->frequency_hz},
                           {"speed_rpm", n},
                           {"speed_per_case_speed", output::json_number(n / rated)},
                           {"excitable", excitable}});
    }
  table.close();

  nlohmann::json j = {
      {"speed_rpm",
       {{"start", speeds.start_rpm}, {"stop", speeds.stop_rpm}, {"count", speeds.count}}},
      {"case_speed_rpm", output::json_number(rated)},
      {"modes_depend_on_speed", false},
      {"mode_groups", modes.size()},
      {"orders", orders.size()},
      {"crossings", crossings},
      {"method", r.method},
      {"tables", {"campbell.csv", "campbell_crossings.csv"}}};
  if (std::isfinite(rated)) j["near_resonances"] = near_resonances_json(r.groups, orders, rated);
  return {j, run_interference_analysis(system, r.groups, orders, rated, speeds.start_rpm,
                                       speeds.stop_rpm, out_dir)};
}

}  // namespace hygear
