#pragma once
// Results of a sweep: the headline numbers of each point's summary.json, the table sweep.csv
// (one row per point: swept values, status, error, headline results) and the "points" list of
// the sweep's summary.json.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analyses/sweep_grid.hpp"

namespace hygear {

struct SweepPointResult {
  SweepPoint point;
  std::string status = "pending";  ///< ok | failed | pending
  std::string error;               ///< why it failed
  std::map<std::string, double> results;
};

/// Every number of the "static", "modal" and "dynamic" sections of a summary.json, by dotted key
/// (numeric arrays of up to 16 entries as key.1 ... key.n; longer arrays and text are left out,
/// and so is the one wall-clock timing, dynamic.vtk_write_s).
std::map<std::string, double> headline_results(const nlohmann::json& summary);

/// sweep.csv: point, the swept keys, status, error, then the union of the headline keys (sorted;
/// nan where a point has no value). Written atomically.
void write_sweep_table(const std::string& path, const std::vector<SweepParameter>& parameters,
                       const std::vector<SweepPointResult>& points);

/// [{id, index, values: {key: value}, status, error?, results: {...}}]; numbers stay numbers.
nlohmann::json sweep_points_json(const std::vector<SweepParameter>& parameters,
                                 const std::vector<SweepPointResult>& points);

}  // namespace hygear
