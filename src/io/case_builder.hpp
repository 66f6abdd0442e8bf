#pragma once
// Internal to the case reader: the model under construction and the name look-ups that the
// separate readers (bodies, stages, connections) share.
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/errors.hpp"
#include "io/yaml_map.hpp"
#include "model/model.hpp"

namespace hygear::io {

/// Tooth data that defines a gear body's blank, kept for deriving its mass properties.
struct GearBlank {
  double reference_radius = 0;
  double face_width = 0;
  double normal_module = 0;
  bool internal = false;
};

/// What a body gave explicitly (0 = not given) and how to derive the rest.
struct BodySpec {
  std::optional<YamlMap> where;  ///< the body's map, for error messages (none for planets)
  bool mass_given = false, inertia_given = false, transverse_given = false;
  double bore_diameter = 0, outer_diameter = 0, rim_thickness = 0;
  std::optional<GearBlank> blank;
};

/// A station of an FE shaft: a body (gear, carrier) or a named shaft node (a ShaftNode body
/// made when read, with its added mass and inertias).
struct ShaftStation {
  double at = 0;  ///< axial position z [m]
  int body = -1;
};
struct ShaftSectionSpec {
  double to = 0;  ///< the section runs up to this axial position [m]
  double outer_diameter = 0, inner_diameter = 0;
};
/// An FE shaft as read, expanded into nodes and elements by build_shaft_lines.
struct ShaftLineSpec {
  std::string name;
  std::vector<ShaftStation> stations;
  std::vector<ShaftSectionSpec> sections;  ///< in axial order, the last ending at the last station
  double youngs_modulus = 0, shear_modulus = 0, density = 0;
  int elements = 0;               ///< per segment between key positions (0: from the length)
  double max_element_length = 0;  ///< [m] (0: the segment's outer diameter)
  AxisValues damping{};
  std::vector<std::pair<double, int>> bearings;  ///< (axial position, bearing index)
  std::optional<YamlMap> where;
};

struct CaseBuilder {
  Model model;
  double density = 7850;             ///< for derived blanks [kg/m^3]
  std::vector<BodySpec> specs;       ///< parallel to model.bodies
  std::vector<ShaftLineSpec> lines;  ///< FE shafts until build_shaft_lines

  /// Appends a body (and its spec) and indexes its name; returns its index.
  int add_body(Body body, BodySpec spec);
  /// Index of the body called name, or -1 (hashed: reading stays linear in the bodies).
  int find_body(const std::string& name) const;
  /// Index of an existing body named by key; fails naming the key and listing the bodies.
  int body(YamlMap& map, const std::string& key, const std::string& name) const;
  /// Fails (on key "name") if name is empty or already in taken; otherwise adds it to taken.
  void claim_name(YamlMap& map, const std::string& kind, const std::string& name,
                  std::unordered_set<std::string>& taken) const;
  /// Sets a gear body's base radius, or checks it against the one it already has.
  void set_base_radius(YamlMap& map, const std::string& key, int body, double rb);

 private:
  std::unordered_map<std::string, int> body_index_;  ///< name -> index into model.bodies
};

/// mass, inertia, transverse_inertia and bore_diameter of a body (or planet template) map.
void read_mass_properties(YamlMap& map, Body& body, BodySpec& spec);

void read_bodies(YamlMap& root, CaseBuilder& b);
void read_planetary_stages(YamlMap& root, CaseBuilder& b);
void read_meshes(YamlMap& root, CaseBuilder& b);
void read_bearings(YamlMap& root, CaseBuilder& b);
void read_shafts(YamlMap& root, CaseBuilder& b);
void read_loads(YamlMap& root, CaseBuilder& b);
/// An FE shaft (a shafts entry with stations) into b.lines (shaft_line_reader.cpp).
void read_shaft_line(YamlMap& shaft, CaseBuilder& b, const std::string& name);
/// A bearing's shaft and at keys: it sits on that FE shaft's node at that position.
void read_bearing_position(YamlMap& bearing, CaseBuilder& b, int bearing_index);
/// The FE shafts' node bodies and beam elements (after shafts and bearings are read).
void build_shaft_lines(CaseBuilder& b);
/// The housing superelement (housing_reader.cpp): its matrices, interface map and body.
void read_housing(YamlMap& root, CaseBuilder& b);
/// flexible_rings (FE rims of ring bodies); fills model.flexible_rings when model.ring is fe.
void read_flexible_rings(YamlMap& root, CaseBuilder& b);
/// Mass properties of gears from their blanks where the case gave none; checks every body.
void derive_mass_properties(CaseBuilder& b);

/// Reads the six spring (or damper) values of a bearing-like map:
/// radial (both) / radial_x / radial_y / axial / tilt / torsion.
AxisValues read_axis_values(YamlMap& map, const char* unit_lin, const char* unit_rot);
/// Helix hand word -> +1 (right) / -1 (left).
int read_hand(YamlMap& map, const std::string& key, bool required);

/// The transient keys of a mesh map: error_amplitude, error_phase_deg, stiffness_variation
/// (fourier | table | contact-ratio). planet: index into per-planet lists, or -1.
void read_mesh_dynamics(YamlMap& map, GearMesh& mesh, std::size_t planets, int planet);

}  // namespace hygear::io
