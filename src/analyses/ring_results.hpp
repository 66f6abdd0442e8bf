#pragma once
// What an FE ring does at a state q, for tables, summaries and VTK. A beam rim node by node:
// its displacements in the polar frame and the section forces and the largest fibre stress at
// the node (the two elements meeting there: forces averaged, stress the larger). A plane-stress
// or 3-D rim cell by cell: the centre's stresses, von Mises stress and strain-energy density.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analyses/gear_system.hpp"
#include "output/vtk_series.hpp"

namespace hygear {

struct RingNodeResults {
  std::vector<double> theta;          ///< node angle [rad]
  std::vector<double> w, u, psi;      ///< [m, m, rad]
  std::vector<double> axial, moment;  ///< hoop force [N], bending moment [N m]
  std::vector<double> stress;         ///< largest fibre stress |N/A| + |M| c / I [Pa]
  /// Per element e (nodes e, e + 1): strain energy 1/2 q_e.K_e q_e over its volume A L
  /// [J/m^3], the larger end's fibre stress [Pa], mean hoop force [N], larger |moment| [N m].
  std::vector<double> element_energy_density, element_stress, element_axial, element_moment;
};

/// Results of the beam rim of FE ring r (index into model.flexible_rings) at q.
RingNodeResults ring_node_results(const GearSystem& system, int r, const Vec& q);

/// Per cell of a plane-stress or 3-D rim (the order of SolidRim::cells), at the cell centre.
struct SolidRimResults {
  std::vector<double> sigma_rr, sigma_tt, tau_rt;  ///< polar stresses [Pa]
  std::vector<double> sigma_zz;                    ///< axial stress [Pa] (3-D only)
  std::vector<double> von_mises;                   ///< [Pa]
  std::vector<double> energy_density;              ///< [J/m^3]
};
SolidRimResults solid_rim_results(const GearSystem& system, int r, const Vec& q);

/// The rim's worst points at q: the largest stress (a beam: fibre stress at a node; a
/// plane-stress rim: von Mises at a cell centre) and the largest radial displacement (beam
/// nodes; a plane-stress rim's nodes), with their angles.
struct RingPeaks {
  double stress = 0, stress_angle = 0;  ///< [Pa, rad]
  double radial = 0, radial_angle = 0;  ///< |u_r| [m, rad]
};
RingPeaks ring_peaks(const GearSystem& system, int r, const Vec& q);

/// ring_peaks during a transient: what does not change (the beam elements' end-force maps, the
/// plane-stress cells' centre strain maps, the nodes' radial directions) is computed once, and
/// peaks() allocates nothing.
class RingPeakMonitor {
 public:
  RingPeakMonitor(const GearSystem& system, int r);
  RingPeaks peaks(const Vec& q);

 private:
  const FlexibleRing& ring_;
  int first_ = 0;
  Vec x_;  ///< the rim's nodal displacements (reduced ring: modes eta)
  std::vector<double> theta_;
  /// Beam: per element the rows giving N and M at its two ends from its six DOFs.
  std::vector<Eigen::Matrix<double, 4, 6>> ends_;
  std::vector<std::array<int, 6>> element_dofs_;
  /// Plane stress / 3-D: per cell D B0 (the Voigt stress at the centre) over its corners'
  /// DOFs, its corner nodes, and work vectors.
  std::vector<Mat> centre_stress_;
  std::vector<std::vector<int>> cell_nodes_;
  Vec cell_u_;
  Eigen::Matrix<double, 6, 1> cell_stress_;
  std::vector<double> cell_theta_;
};

/// The summary's name of ring_peaks' stress: max_fibre_stress_Pa or max_von_mises_stress_Pa.
const char* ring_stress_key(const FlexibleRing& ring);

/// The rim of FE ring r as VtkSeries draws it, and its state at q.
output::RingShape ring_shape(const GearSystem& system, int r);
output::RingState ring_state(const GearSystem& system, int r, const Vec& q);

/// Writes static_ring.csv (one row per node) into path and returns the summary's "ring" object.
nlohmann::json write_ring_table(const GearSystem& system, int r, const Vec& q,
                                const std::string& path);

}  // namespace hygear
