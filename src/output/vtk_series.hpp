#pragma once
// VTK output for ParaView: a .pvd collection of per-step PolyData (.vtp) files, written with
// VTK's XML writer (doc/paraview.md). The scene: each body a closed 3-D surface, its outline
// (vtk_outline.hpp) extruded across its face width about its centre plane, placed at its
// nominal centre and moved by its displacement; each mesh a segment of its line of action
// through its pitch point at the mid face plane, carrying its force; each shaft a polyline
// through its bodies' centres. The scene is serialised by VTK's writer once; a step rewrites
// the changing values in that file image (vtk_file_image.hpp) and writes it; the .pvd grows by
// one entry a step and is valid XML after each (pvd_collection).
// With FE rings, a step is a .vtm multiblock: block "bodies" (the .vtp above) and one block
// per ring, an UnstructuredGrid of the rim (a quad per beam element across the rim's depth),
// drawn by the same convention as the bodies: nominal geometry + scale x displacement_m, the
// arrays true values (scale 0: the undeformed geometry, for Warp By Vector on every block).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace hygear::output {

struct BodyShape {
  std::string name;
  Vec3 centre = Vec3::Zero();  ///< nominal centre in the fixed frame at t = 0 [m]
  double outer_radius = 0;     ///< tip (or disc) radius [m]
  double inner_radius = 0;     ///< root radius (0: draw a disc) [m]
  int teeth = 0;               ///< 0: plain disc
  bool internal = false;       ///< ring gear: teeth point inwards
  /// Drawn thickness across the face [m] (centred on centre.z); 0: kDefaultThickness times
  /// outer_radius (a body with no face width of its own, e.g. a carrier or a shaft node).
  double face_width = 0;
};

/// The thickness of a body drawn without a face width, as a share of its outer radius.
constexpr double kDefaultThickness = 0.2;

struct BodyState {
  Vec3 displacement = Vec3::Zero();   ///< centre displacement [m]
  Vec3 rotation = Vec3::Zero();       ///< small rotation (rx, ry, rz) [rad], elastic part
  double nominal_angle = 0;           ///< rigid rotation about z since t = 0 [rad]
  Vec3 velocity = Vec3::Zero();       ///< centre velocity [m/s]
  Vec3 force = Vec3::Zero();          ///< resultant of the mesh forces on the body [N]
  Vec3 centre_offset = Vec3::Zero();  ///< e.g. planets carried round by the carrier [m]
};

struct MeshLink {
  std::string name;
  int body_a = -1, body_b = -1;  ///< indices into the body list
  /// From a's centre to the pitch point along the line of centres a -> b [m] (a's working pitch
  /// radius); 0: half-way between the centres.
  double pitch_radius_a = 0;
  /// Drawn length along the line of action, centred on the pitch point [m]; 0: a quarter of the
  /// smaller of the two bodies' outer radii.
  double length = 0;
};

/// A mesh at one instant.
struct MeshValues {
  double force = 0;             ///< [N]
  Vec3 normal = Vec3::UnitX();  ///< line of action, from a into b (fixed frame, unit)
};

/// A shaft drawn as a polyline through the centres of its bodies (an FE shaft's nodes).
struct ShaftPath {
  std::string name;
  std::vector<int> bodies;  ///< at least two, indices into the body list
};

/// An FE rim as a grid of quadrangles on its undeformed geometry (a beam rim: its inner and
/// outer fibres; a plane-stress rim: its mesh).
struct RingShape {
  std::string name;
  std::vector<Vec3> points;  ///< [m]
  /// Point indices per cell: 4 a quadrangle (counter-clockwise), 8 a hexahedron (VTK order).
  std::vector<std::vector<int>> cells;
};

/// Named per-point vectors or per-cell values of a rim's state.
struct PointVectors {
  std::string name;
  std::vector<Vec3> values;
};
struct CellValues {
  std::string name;
  std::vector<double> values;
};

/// A rim's state: the displacement of every point (the bodies' convention: drawn at nominal +
/// scale x displacement, written unscaled as displacement_m), further point vectors (e.g. the
/// beam section's rotation) and cell values (energy density, stresses).
struct RingState {
  std::vector<Vec3> displacement;  ///< [m]
  std::vector<PointVectors> point_vectors;
  std::vector<CellValues> cell_values;
};

class VtkSeries {
 public:
  /// dir/basename.pvd plus dir/basename_<step>.vtp. displacement_scale magnifies the elastic
  /// displacements and rotations in the geometry (fields are always true values).
  VtkSeries(std::string dir, std::string basename, std::vector<BodyShape> bodies,
            std::vector<MeshLink> meshes, double displacement_scale = 1.0,
            std::vector<RingShape> rings = {}, std::vector<ShaftPath> shafts = {});
  ~VtkSeries();
  VtkSeries(const VtkSeries&) = delete;
  VtkSeries& operator=(const VtkSeries&) = delete;

  /// Writes one time step [s], one MeshValues per mesh: fills the changing arrays of the file
  /// image (vtk_file_image.hpp) and writes it. Throws std::runtime_error on I/O failure (the
  /// step is then not listed).
  void write(double time, const std::vector<BodyState>& bodies,
             const std::vector<MeshValues>& meshes, const std::vector<RingState>& rings = {});
  int steps_written() const;
  const std::string& pvd_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hygear::output
