#include "analyses/bearing_linearisation.hpp"

#include <cmath>

#include "analyses/bearing_force.hpp"
#include "analyses/gear_system.hpp"
#include "analyses/static_analysis.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"

namespace hygear {

namespace {
constexpr int kMaxPasses = 50;
constexpr double kTolerance = 1e-9;
constexpr double kLoadFloor = 1e-3;  ///< of F_ref: an unloaded bearing keeps a finite stiffness
}  // namespace

Model linearise_bearings(Model model, const StaticSettings& settings, nlohmann::json* report) {
  std::vector<int> laws;
  for (std::size_t b = 0; b < model.bearings.size(); ++b)
    if (model.bearings[b].law_exponent > 0) laws.push_back(static_cast<int>(b));
  if (report) *report = nullptr;
  if (laws.empty()) return model;
  std::vector<std::array<double, 2>> reference;
  for (int b : laws)
    reference.push_back({model.bearings[b].stiffness[0], model.bearings[b].stiffness[1]});
  std::vector<double> load(laws.size(), 0.0), factor(laws.size(), 1.0);
  StaticSettings s = settings;
  s.revolution_steps = 0;
  for (int pass = 1; pass <= kMaxPasses; ++pass) {
    const GearSystem system(model);
    const Configuration config = system.configuration_at(settings.carrier_angle);
    const StaticState state = StaticSolver(system, s).solve(config, {});
    const std::vector<Vec3> f = static_bearing_forces(system, config, state.q);
    double change = 0;
    for (std::size_t i = 0; i < laws.size(); ++i) {
      Bearing& br = model.bearings[laws[i]];
      load[i] = std::hypot(f[laws[i]].x(), f[laws[i]].y());
      const double F = std::max(load[i], kLoadFloor * br.law_reference_load);
      const double next = std::pow(F / br.law_reference_load, 1.0 / br.law_exponent);
      change = std::max(change, std::abs(next - factor[i]) / next);
      factor[i] = next;
      br.stiffness[0] = reference[i][0] * next;
      br.stiffness[1] = reference[i][1] * next;
    }
    if (change < kTolerance) {
      if (report) {
        nlohmann::json j = nlohmann::json::array();
        for (std::size_t i = 0; i < laws.size(); ++i) {
          const Bearing& br = model.bearings[laws[i]];
          j.push_back({{"bearing", br.name},
                       {"exponent_n", br.law_exponent},
                       {"reference_load_N", br.law_reference_load},
                       {"static_radial_load_N", load[i]},
                       {"stiffness_factor", factor[i]},
                       {"radial_stiffness_N_per_m", {br.stiffness[0], br.stiffness[1]}}});
        }
        *report = {{"passes", pass}, {"bearings", j}};
      }
      log::info("load-dependent bearings linearised at the static load (" + std::to_string(pass) +
                " passes)");
      return model;
    }
  }
  throw NumericalError("load-dependent bearings: the radial stiffness did not settle in " +
                       std::to_string(kMaxPasses) + " static passes");
}

}  // namespace hygear
