#include "analyses/sweep_table.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "output/csv_writer.hpp"
#include "output/json_file.hpp"

namespace hygear {

namespace {

constexpr std::size_t kMaxArrayEntries = 16;

void flatten(const nlohmann::json& j, const std::string& key, std::map<std::string, double>& out) {
  if (j.is_number()) {
    out[key] = j.get<double>();
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, key + "." + k, out);
  } else if (j.is_array() && j.size() <= kMaxArrayEntries) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (j[i].is_number()) out[key + "." + std::to_string(i + 1)] = j[i].get<double>();
  }
}

// A swept value as JSON: a number when it reads as one, else the text.
nlohmann::json value_json(const std::string& s) {
  std::istringstream in(s);
  double v = 0;
  in >> v;
  if (!in.fail() && (in >> std::ws).eof() && std::isfinite(v)) return v;
  return s;
}

}  // namespace

std::map<std::string, double> headline_results(const nlohmann::json& summary) {
  std::map<std::string, double> out;
  for (const char* section : {"static", "modal", "dynamic"})
    if (summary.contains(section)) flatten(summary[section], section, out);
  // Wall-clock timings are not results: the table of a resumed or distributed sweep is the
  // one a single run writes (doc/sweeps.md). The point's summary.json keeps them.
  out.erase("dynamic.vtk_write_s");
  return out;
}

void write_sweep_table(const std::string& path, const std::vector<SweepParameter>& parameters,
                       const std::vector<SweepPointResult>& points) {
  std::set<std::string> keys;
  for (const SweepPointResult& p : points)
    for (const auto& [k, v] : p.results) keys.insert(k);
  std::vector<std::string> header{"point"};
  for (const SweepParameter& p : parameters) header.push_back(p.key);
  header.push_back("status");
  header.push_back("error");
  header.insert(header.end(), keys.begin(), keys.end());
  output::CsvWriter csv(path, header);
  for (const SweepPointResult& p : points) {
    std::vector<std::string> labels{p.point.id()};
    labels.insert(labels.end(), p.point.values.begin(), p.point.values.end());
    labels.push_back(p.status);
    labels.push_back(p.error);
    std::vector<double> values;
    for (const std::string& k : keys) {
      const auto it = p.results.find(k);
      values.push_back(it == p.results.end() ? NAN : it->second);
    }
    csv.row(labels, values);
  }
  csv.close();
}

nlohmann::json sweep_points_json(const std::vector<SweepParameter>& parameters,
                                 const std::vector<SweepPointResult>& points) {
  nlohmann::json list = nlohmann::json::array();
  for (const SweepPointResult& p : points) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t k = 0; k < parameters.size(); ++k)
      values[parameters[k].key] = value_json(p.point.values[k]);
    nlohmann::json results = nlohmann::json::object();
    for (const auto& [k, v] : p.results) results[k] = output::json_number(v);
    nlohmann::json j = {{"id", p.point.id()},
                        {"index", p.point.index},
                        {"values", values},
                        {"status", p.status},
                        {"results", results}};
    if (!p.error.empty()) j["error"] = p.error;
    list.push_back(std::move(j));
  }
  return list;
}

}  // namespace hygear
