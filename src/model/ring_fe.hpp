#pragma once
// The flexible ring gear as a finite-element rim (issue 10): a closed circle of straight
// two-node in-plane Timoshenko beams through the rim's centroid (doc/theory.md §14). Node j
// sits at angle theta_j = first_node_angle + 2 pi j / elements on the neutral radius, with the
// DOFs (w radial outward, u tangential in +theta, psi section rotation about +z) [m, m, rad].
// SI units throughout.
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "model/solid_rim.hpp"

namespace hygear {

struct RingSection {
  double area = 0;             ///< rim cross-section below the tooth root [m^2]
  double inertia = 0;          ///< second moment about the axis normal to the ring plane [m^4]
  double youngs_modulus = 0;   ///< [Pa]
  double poisson_ratio = 0.3;  ///< [-]
  double density = 0;          ///< [kg/m^3]
  double shear_factor = 0;     ///< kappa (Cowper 1966 for the section) [-]
  double added_mass_per_length = 0;     ///< the teeth, smeared on the rim [kg/m]
  double added_inertia_per_length = 0;  ///< the teeth's rotary inertia about the rim [kg m]
  double extreme_fibre = 0;    ///< distance of the outermost fibre from the centroid [m] (stress)
  bool shear = true;           ///< false: Euler-Bernoulli (shear rigid)
  bool rotary_inertia = true;  ///< false: no rho I on psi

  double shear_modulus() const { return youngs_modulus / (2 * (1 + poisson_ratio)); }
};

struct RingMesh {
  double radius = 0;            ///< neutral (centroid) radius [m]
  int elements = 0;             ///< straight elements around the circle (>= 3)
  double first_node_angle = 0;  ///< [rad]
  RingSection section;
};

/// A discrete support (bolt, spline key) of the rim: springs from the point of the section at
/// radius `radius` on the ray theta to the ground, radial and tangential in the polar frame,
/// and axial (z) on a 3-D solid rim (the beam and plane-stress rims leave z and the tilts to
/// the ring body's lumped supports).
struct RingSupport {
  double theta = 0;         ///< [rad]
  double radius = 0;        ///< attachment radius (carried rigidly by the section) [m]
  double k_radial = 0;      ///< [N/m]
  double k_tangential = 0;  ///< [N/m]
  double c_radial = 0;      ///< [N s/m]
  double c_tangential = 0;  ///< [N s/m]
  double k_axial = 0;       ///< [N/m], 3-D solid rims
  double c_axial = 0;       ///< [N s/m], 3-D solid rims
};

/// A continuous elastic foundation on the outer surface (radius `radius`), per unit length of
/// the neutral circle [N/m^2]; zero = none. A fixed outer surface is the foundation
/// kFixedFoundation E in every direction (E the rim's modulus): a penalty whose compliance is
/// 1e-6 of an elastic layer of the rim's own modulus one metre thick (doc/theory.md §14).
struct RingFoundation {
  double radius = 0;
  double k_radial = 0;
  double k_tangential = 0;
  double k_axial = 0;  ///< 3-D solid rims
  bool fixed = false;  ///< the outer surface held (the stiffnesses are the penalty)
};
constexpr double kFixedFoundation = 1e4;

/// A reduced ring (doc/theory.md §14, "Reduced ring"): the lowest modes of the supported rim,
/// q_ring = modes eta (mass-normalised), and per element the residual flexibility of its six
/// DOFs, (K^-1 - modes Lambda^-1 modes^T) on the element's block, which goes in series with a
/// contact on that element. Computed by analyses/ring_reduction before the DofMap is built.
struct RingBasis {
  Mat modes;                                          ///< 3 N x m
  Vec omega2;                                         ///< m [rad^2/s^2]
  Mat damping;                                        ///< m x m: modes^T C_supports modes
  std::vector<Eigen::Matrix<double, 6, 6>> residual;  ///< per element [m/N, ...]
};

/// The FE ring that replaces the in-plane motion (x, y, rz) of a ring body when the model
/// uses `model.ring: fe`. The body keeps its out-of-plane axes (z, tilts) as a rigid body,
/// except on a 3-D solid rim, which carries all six.
/// The rim is the beam circle `mesh`, or, when `solid` is set, a plane-stress or 3-D mesh of
/// the toothed ring (solid_rim.hpp; then `mesh` is not used).
struct FlexibleRing {
  int body = -1;  ///< the ring body it replaces in-plane
  RingMesh mesh;
  std::vector<RingSupport> supports;
  RingFoundation foundation;
  /// Bubble compliance of the moving contact in series with the mesh spring (theory §14).
  bool bubble = true;
  /// Ring modes retained (0: the full FE rim); with them the residual flexibility.
  int retained_modes = 0;
  /// Coupled modes below this are compared with the unreduced model [Hz] (0: the default, half
  /// the highest retained ring mode).
  double frequency_limit_hz = 0;
  std::shared_ptr<const RingBasis> basis;  ///< set when retained_modes > 0
  std::shared_ptr<const SolidRim> solid;   ///< set for a plane-stress rim

  bool reduced() const { return retained_modes > 0; }
  bool is_solid() const { return solid != nullptr; }
  /// A 3-D solid rim: it also carries the ring body's z and tilts.
  bool is_3d() const { return solid && solid->is_3d(); }
  /// DOFs the ring adds to the model: 3 per beam node, 2 per plane-stress node, 3 per 3-D node,
  /// or one per retained mode.
  int dof_count() const {
    if (reduced()) return retained_modes;
    return solid ? solid->dof_count() : 3 * mesh.elements;
  }
};

/// The ring's nodal displacements in the global vector q whose ring block starts at first (a
/// beam rim: 3 N, w, u, psi per node; a solid rim: x, y (, z) per node): the block itself, or modes
/// eta for a reduced ring.
Vec ring_nodal_displacements(const FlexibleRing& ring, int first, const Vec& q);

/// A plane-stress or 3-D rim's supports: for each support the indices into ring.solid->supports of
/// the nodes nearer its angle than any other support's. A support without a node is an
/// std::invalid_argument naming it.
std::vector<std::vector<int>> support_node_sets(const FlexibleRing& ring);

/// Cowper's shear factors (J. Appl. Mech. 33 (1966) 335, Table 1).
inline double cowper_circle(double nu) {
  return 6 * (1 + nu) / (7 + 6 * nu);
}
/// Hollow circular tube, m = inner / outer radius (Cowper 1966, Table 1); m = 0 is the circle.
inline double cowper_hollow_circle(double nu, double m) {
  const double a = (1 + m * m) * (1 + m * m);
  return 6 * (1 + nu) * a / ((7 + 6 * nu) * a + (20 + 12 * nu) * m * m);
}
inline double cowper_rectangle(double nu) {
  return 10 * (1 + nu) / (12 + 11 * nu);
}

}  // namespace hygear
