#pragma once
// Campbell diagram: the natural frequencies against the input speed with the excitation orders
// (mesh harmonics 1-3, shaft rotations) as lines through the origin, and their crossings
// (doc/campbell.md). The model has no gyroscopic or centrifugal terms (doc/theory.md, "Not
// modelled"), so its modes do not depend on speed: they are computed once, at the case's
// operating point (load-dependent bearings at their static load), and each crossing is exact:
// n = f_mode / (h f_order per rpm).
#include <nlohmann/json.hpp>
#include <string>

#include "analyses/gear_system.hpp"
#include "model/analysis_settings.hpp"

namespace hygear {

struct SpeedRange {
  double start_rpm = 0, stop_rpm = 0;  ///< input speed, both ends included [rpm]
  int count = 0;                       ///< points, >= 2
};

/// Parses START:STOP:COUNT ("0:1800:181"); InputError naming `option` otherwise.
SpeedRange parse_speed_range(const std::string& text, const std::string& option);

struct CampbellResult {
  nlohmann::json campbell;      ///< summary.json "campbell"
  nlohmann::json interference;  ///< summary.json "interference" (null without a planet stage)
};

/// Writes campbell.csv (speed against every mode group and order line), campbell_crossings.csv
/// (order, mode, crossing speed) and interference.csv (the same modes by nodal diameter against
/// the planet-mesh harmonics at the case's speed, analyses/interference.hpp) and returns the
/// summary.json "campbell" and "interference" objects.
CampbellResult run_campbell_analysis(const GearSystem& system, const ModalSettings& settings,
                                     const SpeedRange& speeds, const std::string& out_dir);

}  // namespace hygear
