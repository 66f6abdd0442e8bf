#pragma once
// Test support: case texts with FE shafts (a cantilever, a simply supported shaft, the
// wtg-1.5mw gearbox with its shafts as one-element beams or as FE lines).
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <string>

#include "support/case_text.hpp"

namespace hygear::test {

/// A case in the full DOF set with one fixed body, "ground", to clamp shafts on.
inline std::string shaft_case_head() {
  return "name: shaft\nmodel: {dof_set: full}\nbodies:\n  - {name: ground, fixed: true}\n";
}

/// Cantilever clamped at z = 0 (the fixed body) with a free node "tip" at z = L.
inline std::string cantilever_case(double L, double D, double d, int elements) {
  std::ostringstream y;
  y.precision(17);
  y << shaft_case_head() << "shafts:\n  - name: s\n    elements: " << elements
    << "\n    outer_diameter: " << D << "\n    inner_diameter: " << d
    << "\n    stations:\n      - {at: 0.0, body: ground}\n      - {at: " << L << ", name: tip}\n";
  return y.str();
}

/// A shaft on two bearings at its ends: stiff radially (1e15 N/m), free to tilt; one of them
/// holds it axially; the rotation about the axis is free.
inline std::string simply_supported_case(double L, double D, int elements) {
  std::ostringstream y;
  y.precision(17);
  y << shaft_case_head() << "shafts:\n  - name: s\n    elements: " << elements
    << "\n    outer_diameter: " << D << "\n    stations:\n      - {at: 0.0, name: a}\n"
    << "      - {at: " << L << ", name: b}\n"
    << "bearings:\n  - {name: left, shaft: s, at: 0.0, radial: 1.0e15, axial: 1.0e9}\n"
    << "  - {name: right, shaft: s, at: " << L << ", radial: 1.0e15}\n";
  return y.str();
}

/// cases/wtg-1.5mw without its FE ring, the shafts either as today's one-element beams or as FE
/// lines of `elements` elements between the same two gears; E and G scaled by `stiffen`.
inline std::string wtg_shafts_case(bool as_line, int elements, double stiffen = 1.0) {
  YAML::Node c = YAML::LoadFile(source_path("cases/wtg-1.5mw/case.yaml"));
  c.remove("flexible_rings");
  YAML::Node shafts = c["shafts"];
  for (std::size_t i = 0; i < shafts.size(); ++i) {
    YAML::Node s = shafts[i];
    const YAML::Node beam = s["beam"];
    const double L = beam["length"].as<double>(), D = beam["outer_diameter"].as<double>();
    if (!as_line) {
      s["beam"]["youngs_modulus"] = 2.06e11 * stiffen;
      s["beam"]["shear_modulus"] = 7.9e10 * stiffen;
      continue;
    }
    const std::string a = s["bodies"][0].as<std::string>(), b = s["bodies"][1].as<std::string>();
    YAML::Node line;
    line["name"] = s["name"];
    line["elements"] = elements;
    line["outer_diameter"] = D;
    line["youngs_modulus"] = 2.06e11 * stiffen;
    line["shear_modulus"] = 7.9e10 * stiffen;
    YAML::Node first, last;
    first["at"] = 0.0, first["body"] = a;
    last["at"] = L, last["body"] = b;
    line["stations"].push_back(first);
    line["stations"].push_back(last);
    shafts[i] = line;
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << c;
  return out.c_str();
}

}  // namespace hygear::test
