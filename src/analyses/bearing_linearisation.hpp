#pragma once
// Load-dependent bearings (Bearing::law_exponent > 0; doc/theory.md, "Bearings"): the radial
// stiffness k = k_ref (F / F_ref)^(1/n) linearised at the static radial load F, found by
// fixed-point iteration on the static equilibrium (input torque, gravity, errors) at the
// carrier's reference angle: k_{i+1} = k_ref (max(F(k_i), F_ref 1e-3) / F_ref)^(1/n), until
// every k changes by less than 1e-9 relative. The returned model carries the linearised values.
#include <nlohmann/json.hpp>

#include "model/analysis_settings.hpp"
#include "model/model.hpp"

namespace hygear {

/// A model with no load-dependent bearing is returned unchanged (report null). Throws
/// NumericalError if the iteration does not settle in 50 passes.
Model linearise_bearings(Model model, const StaticSettings& settings, nlohmann::json* report);

}  // namespace hygear
