#include "analyses/modal_analysis.hpp"

#include <cmath>

#include "analyses/excitation_orders.hpp"
#include "core/errors.hpp"
#include "modal/generalized_eigen.hpp"
#include "output/csv_writer.hpp"

namespace hygear {

namespace {
/// A mode whose strain energy is below this share of its elements' energy scale is rigid (a
/// rigid-body mode measures below 1e-17 in the bundled cases; an elastic mode would need omega
/// below 3e-7 of its stiffest element's own frequency).
constexpr double kRigidModeEnergy = 1e-13;
}  // namespace

ModalResult compute_modes(const GearSystem& system, const Configuration& config,
                          const ModalSettings& settings) {
  const Assembler& as = system.assembler();
  const std::vector<Element> els = as.elements(config);
  SpMat K;
  as.assemble(els, K, nullptr);
  modal::EigenOptions opt;
  opt.method = settings.method == "dense"          ? modal::EigenMethod::Dense
               : settings.method == "shift-invert" ? modal::EigenMethod::ShiftInvert
               : settings.method == "slepc"        ? modal::EigenMethod::Slepc
                                                   : modal::EigenMethod::Auto;
  opt.count = settings.count;
  opt.dense_limit = ModalSettings::kDenseLimit;
  const int n = system.dofs().size();
  const int limit = settings.max_count(n);  // also checked when the case is read
  if (settings.count > limit)
    throw InputError(system.model().source_file, 0, "analyses.modal.count",
                     "asks for " + std::to_string(settings.count) + " modes but the model has " +
                         std::to_string(n) + " DOFs (at most " + std::to_string(limit) +
                         " with this method)");
  opt.solver = settings.solver;
  // Shift below the lowest mode, scaled to the problem: -(2 pi 1 Hz)^2.
  opt.shift = -std::pow(2 * kPi, 2);
  const modal::EigenResult er = modal::solve_generalized(K, as.mass(), opt);

  ModalResult r;
  r.method = er.method;
  r.modes = er.modes;
  r.frequencies_hz = er.omega2.cwiseMax(0.0).cwiseSqrt() / (2 * kPi);
  r.groups = classify_modes(system.model(), system.dofs(), r.frequencies_hz, r.modes, as.mass());
  // Modal strain energy share: phi_e^T k_e phi_e / phi^T K phi (element by element).
  const int nmodes = static_cast<int>(r.modes.cols());
  r.strain_energy = Mat::Zero(static_cast<int>(els.size()), nmodes);
  r.ring_strain_energy = Vec::Zero(nmodes);
  for (const Element& e : els) r.element_names.push_back(e.name);
  std::vector<double> energy(els.size());
  for (int m = 0; m < nmodes; ++m) {
    const Vec phi = r.modes.col(m);
    const double total = phi.dot(K * phi);
    // A rigid-body mode strains nothing: its total is rounding, far below the energy its motion
    // would put into the elements if they were strained (sum of |k_e| |phi_e|^2); its shares
    // stay 0 rather than rounding over rounding.
    double scale = 0;
    for (std::size_t e = 0; e < els.size(); ++e) {
      Vec pe(els[e].dofs.size());
      for (std::size_t i = 0; i < els[e].dofs.size(); ++i) pe(i) = phi(els[e].dofs[i]);
      energy[e] = pe.dot(els[e].k * pe);
      scale += els[e].k.norm() * pe.squaredNorm();
    }
    if (!(total > kRigidModeEnergy * scale)) continue;
    for (std::size_t e = 0; e < els.size(); ++e) {
      r.strain_energy(static_cast<int>(e), m) = energy[e] / total;
      if (els[e].kind == ElementKind::Ring)
        r.ring_strain_energy(m) += r.strain_energy(static_cast<int>(e), m);
    }
  }
  return r;
}

nlohmann::json run_modal_analysis(GearSystem& system, const ModalSettings& settings,
                                  const std::string& out_dir) {
  const ModalResult r = compute_modes(system, Configuration::initial(system.model()), settings);
  const DofMap& dofs = system.dofs();
  const int nmodes = static_cast<int>(r.modes.cols());
  std::vector<std::string> type_of(nmodes), group_of(nmodes);
  nlohmann::json groups = nlohmann::json::array();
  for (std::size_t g = 0; g < r.groups.size(); ++g) {
    const ModeGroup& mg = r.groups[g];
    for (int m : mg.modes) type_of[m] = mg.type, group_of[m] = std::to_string(g + 1);
    std::vector<int> numbers;
    double ring_share = 0;
    for (int m : mg.modes) numbers.push_back(m + 1), ring_share += r.ring_strain_energy(m);
    groups.push_back({{"frequency_hz", mg.frequency_hz},
                      {"type", mg.type},
                      {"multiplicity", mg.modes.size()},
                      {"mode_numbers", numbers}});
    if (!system.model().flexible_rings.empty())
      groups.back()["ring_strain_energy_share"] = ring_share / mg.modes.size();
  }
  {
    output::CsvWriter csv(out_dir + "/modal_frequencies.csv",
                          {"mode", "group", "type", "frequency_hz", "omega_rad_per_s"});
    for (int m = 0; m < nmodes; ++m)
      csv.row({std::to_string(m + 1), group_of[m], type_of[m]},
              {r.frequencies_hz(m), 2 * kPi * r.frequencies_hz(m)});
    csv.close();
  }
  {
    std::vector<std::string> header = {"dof", "body", "coordinate", "unit"};
    for (int m = 0; m < nmodes; ++m) header.push_back("mode" + std::to_string(m + 1));
    output::CsvWriter csv(out_dir + "/modal_shapes.csv", header);
    for (int i = 0; i < dofs.size(); ++i) {
      std::vector<double> row(nmodes);
      for (int m = 0; m < nmodes; ++m) row[m] = r.modes(i, m);
      csv.row({std::to_string(i), system.model().bodies[dofs.body_of(i)].name, dofs.coordinate(i),
               dofs.is_rotation(i) ? "rad" : "m"},
              row);
    }
    csv.close();
  }
  {
    std::vector<std::string> header = {"mode", "frequency_hz"};
    for (const std::string& n : r.element_names) header.push_back(n);
    output::CsvWriter csv(out_dir + "/modal_strain_energy.csv", header);
    for (int m = 0; m < nmodes; ++m) {
      std::vector<double> row = {r.frequencies_hz(m)};
      for (int e = 0; e < r.strain_energy.rows(); ++e) row.push_back(r.strain_energy(e, m));
      csv.row({std::to_string(m + 1)}, row);
    }
    csv.close();
  }
  std::vector<double> f(r.frequencies_hz.data(), r.frequencies_hz.data() + nmodes);
  nlohmann::json j = {
      {"frequencies_hz", f},
      {"modes", groups},
      {"method", r.method},
      {"tables", {"modal_frequencies.csv", "modal_shapes.csv", "modal_strain_energy.csv"}}};
  const Model& model = system.model();
  if (model.loads.input && model.loads.input->speed_rpm > 0) {
    const std::vector<ExcitationOrder> orders = excitation_orders(system);
    j["near_resonances"] = near_resonances_json(r.groups, orders, model.loads.input->speed_rpm);
    j["near_resonance_tolerance"] = kNearResonance;
  }
  return j;
}

nlohmann::json near_resonances_json(const std::vector<ModeGroup>& groups,
                                    const std::vector<ExcitationOrder>& orders, double input_rpm) {
  nlohmann::json list = nlohmann::json::array();
  for (const NearResonance& n : near_resonances(groups, orders, input_rpm, kNearResonance)) {
    std::vector<int> numbers;
    for (int m : n.mode->modes) numbers.push_back(m + 1);
    list.push_back({{"frequency_hz", n.mode->frequency_hz},
                    {"type", n.mode->type},
                    {"mode_numbers", numbers},
                    {"excitation", n.order->label()},
                    {"excitation_hz", n.excitation_hz},
                    {"separation_percent", 100 * n.separation},
                    {"excitable", n.order->can_excite(n.mode->type)}});
  }
  return list;
}

}  // namespace hygear
