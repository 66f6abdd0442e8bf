#include "analyses/ring_results.hpp"

#include <algorithm>
#include <cmath>

#include "assembly/plane_stress.hpp"
#include "assembly/ring_beam.hpp"
#include "assembly/solid_hex.hpp"
#include "output/csv_writer.hpp"

namespace hygear {

RingNodeResults ring_node_results(const GearSystem& system, int r, const Vec& q) {
  const FlexibleRing& ring = system.model().flexible_rings[r];
  const int N = ring.mesh.elements;
  const Vec x = ring_nodal_displacements(ring, system.dofs().ring_first(r), q);
  RingNodeResults out;
  out.theta.resize(N), out.w.resize(N), out.u.resize(N), out.psi.resize(N);
  out.axial.assign(N, 0.0), out.moment.assign(N, 0.0), out.stress.assign(N, 0.0);
  for (int j = 0; j < N; ++j) {
    out.theta[j] = ring_node_angle(ring.mesh, j);
    out.w[j] = x(3 * j), out.u[j] = x(3 * j + 1), out.psi[j] = x(3 * j + 2);
  }
  out.element_energy_density.resize(N), out.element_stress.resize(N);
  out.element_axial.resize(N), out.element_moment.resize(N);
  const RingSection& sec = ring.mesh.section;
  for (int e = 0; e < N; ++e) {
    const RingElementMatrices em = ring_element_matrices(ring.mesh, e);
    double qe[6];
    for (int i = 0; i < 6; ++i) qe[i] = x(em.dofs[i]);
    const RingSectionForces f = ring_section_forces(ring.mesh, e, qe);
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> v(qe);
    const double length = 2 * ring.mesh.radius * std::sin(kPi / N);
    out.element_energy_density[e] = 0.5 * v.dot(em.K * v) / (sec.area * length);
    out.element_stress[e] = std::max(f.stress[0], f.stress[1]);
    out.element_axial[e] = 0.5 * (f.axial[0] + f.axial[1]);
    out.element_moment[e] =
        std::abs(f.moment[0]) > std::abs(f.moment[1]) ? f.moment[0] : f.moment[1];
    const int nodes[2] = {e, (e + 1) % N};
    for (int k = 0; k < 2; ++k) {
      const int j = nodes[k];
      out.axial[j] += 0.5 * f.axial[k];
      out.moment[j] += 0.5 * f.moment[k];
      out.stress[j] = std::max(out.stress[j], f.stress[k]);
    }
  }
  return out;
}

namespace {

// Radial and tangential displacement of a plane-stress or 3-D rim's node j.
std::pair<double, double> polar(const SolidRim& rim, const Vec& x, int j) {
  const double t = polar_angle(rim.mesh.nodes[j]), c = std::cos(t), s = std::sin(t);
  const int d = rim.dimension();
  return {c * x(d * j) + s * x(d * j + 1), -s * x(d * j) + c * x(d * j + 1)};
}

// A solid rim cell's centre stress and strain (Voigt xx, yy, zz, xy, yz, zx; plane stress with
// the zz, yz, zx rows zero) as linear maps of its corners' DOFs (d per corner).
struct CentreMaps {
  Mat stress, strain;  ///< 6 x (d corners)
};
CentreMaps centre_maps(const SolidRim& rim, const MeshCell& cell) {
  const int d = rim.dimension(), n = static_cast<int>(cell.nodes.size());
  CentreMaps out{Mat::Zero(6, d * n), Mat::Zero(6, d * n)};
  static constexpr int kPlaneRow[3] = {0, 1, 3};  // xx, yy, xy
  if (d == 2) {
    const PlaneStressMaterial mat{rim.youngs_modulus, rim.poisson_ratio, rim.density,
                                  rim.thickness};
    Eigen::Matrix<double, 4, 2> corners;
    for (int i = 0; i < 4; ++i) corners.row(i) = rim.mesh.nodes[cell.nodes[i]].head<2>();
    for (int i = 0; i < 8; ++i) {
      const PlaneStressPoint p =
          plane_stress_centre(corners, mat, Eigen::Matrix<double, 8, 1>::Unit(i));
      for (int k = 0; k < 3; ++k)
        out.stress(kPlaneRow[k], i) = p.stress(k), out.strain(kPlaneRow[k], i) = p.strain(k);
    }
    return out;
  }
  const SolidMaterial mat{rim.youngs_modulus, rim.poisson_ratio, rim.density};
  Eigen::Matrix<double, 8, 3> corners;
  for (int i = 0; i < 8; ++i) corners.row(i) = rim.mesh.nodes[cell.nodes[i]].transpose();
  for (int i = 0; i < 24; ++i) {
    const SolidPoint p = solid_hex_centre(corners, mat, Eigen::Matrix<double, 24, 1>::Unit(i));
    out.stress.col(i) = p.stress, out.strain.col(i) = p.strain;
  }
  return out;
}

// The cell's corner DOFs gathered from the rim's nodal displacements x.
Vec cell_dofs(const SolidRim& rim, const MeshCell& cell, const Vec& x) {
  const int d = rim.dimension();
  Vec u(d * static_cast<int>(cell.nodes.size()));
  for (std::size_t i = 0; i < cell.nodes.size(); ++i)
    u.segment(d * static_cast<int>(i), d) = x.segment(d * cell.nodes[i], d);
  return u;
}

// The worst cell (von Mises, at its first corner's angle) and node (|u_r|) of a plane-stress
// rim from its cell results and nodal displacements x.
RingPeaks solid_peaks(const SolidRim& rim, const SolidRimResults& res, const Vec& x) {
  RingPeaks p;
  for (std::size_t e = 0; e < res.von_mises.size(); ++e)
    if (res.von_mises[e] > p.stress) {
      const MeshCell& cell = rim.mesh.cells[static_cast<std::size_t>(rim.cells[e])];
      p.stress = res.von_mises[e], p.stress_angle = polar_angle(rim.mesh.nodes[cell.nodes[0]]);
    }
  for (int j = 0; j < static_cast<int>(rim.mesh.nodes.size()); ++j) {
    const double ur = std::abs(polar(rim, x, j).first);
    if (ur > p.radial) p.radial = ur, p.radial_angle = polar_angle(rim.mesh.nodes[j]);
  }
  return p;
}

}  // namespace

SolidRimResults solid_rim_results(const GearSystem& system, int r, const Vec& q) {
  const FlexibleRing& ring = system.model().flexible_rings[r];
  const SolidRim& rim = *ring.solid;
  const Vec x = ring_nodal_displacements(ring, system.dofs().ring_first(r), q);
  SolidRimResults out;
  const std::size_t n = rim.cells.size();
  out.sigma_rr.resize(n), out.sigma_tt.resize(n), out.tau_rt.resize(n);
  out.von_mises.resize(n), out.energy_density.resize(n);
  if (rim.is_3d()) out.sigma_zz.resize(n);
  for (std::size_t e = 0; e < n; ++e) {
    const MeshCell& cell = rim.mesh.cells[static_cast<std::size_t>(rim.cells[e])];
    const CentreMaps maps = centre_maps(rim, cell);
    const Vec u = cell_dofs(rim, cell, x);
    const Eigen::Matrix<double, 6, 1> stress = maps.stress * u, strain = maps.strain * u;
    Vec3 centre = Vec3::Zero();
    for (const int i : cell.nodes) centre += rim.mesh.nodes[i] / double(cell.nodes.size());
    const double t = polar_angle(centre), c = std::cos(t), s = std::sin(t);
    const double sx = stress(0), sy = stress(1), txy = stress(3);
    out.sigma_rr[e] = c * c * sx + s * s * sy + 2 * c * s * txy;
    out.sigma_tt[e] = s * s * sx + c * c * sy - 2 * c * s * txy;
    out.tau_rt[e] = (sy - sx) * c * s + (c * c - s * s) * txy;
    if (rim.is_3d()) out.sigma_zz[e] = stress(2);
    out.von_mises[e] = von_mises(stress);
    out.energy_density[e] = 0.5 * strain.dot(stress);
  }
  return out;
}

const char* ring_stress_key(const FlexibleRing& ring) {
  return ring.is_solid() ? "max_von_mises_stress_Pa" : "max_fibre_stress_Pa";
}

RingPeaks ring_peaks(const GearSystem& system, int r, const Vec& q) {
  const FlexibleRing& ring = system.model().flexible_rings[r];
  RingPeaks p;
  if (!ring.is_solid()) {
    const RingNodeResults res = ring_node_results(system, r, q);
    for (std::size_t j = 0; j < res.theta.size(); ++j) {
      if (res.stress[j] > p.stress) p.stress = res.stress[j], p.stress_angle = res.theta[j];
      if (std::abs(res.w[j]) > p.radial)
        p.radial = std::abs(res.w[j]), p.radial_angle = res.theta[j];
    }
    return p;
  }
  return solid_peaks(*ring.solid, solid_rim_results(system, r, q),
                     ring_nodal_displacements(ring, system.dofs().ring_first(r), q));
}

RingPeakMonitor::RingPeakMonitor(const GearSystem& system, int r)
    : ring_(system.model().flexible_rings[r]), first_(system.dofs().ring_first(r)) {
  x_ = ring_nodal_displacements(ring_, first_, Vec::Zero(system.dofs().size()));
  if (ring_.is_solid()) {  // the centre stress is linear in the corner displacements
    const SolidRim& rim = *ring_.solid;
    for (const int c : rim.cells) {
      const MeshCell& cell = rim.mesh.cells[static_cast<std::size_t>(c)];
      centre_stress_.push_back(centre_maps(rim, cell).stress);
      cell_nodes_.push_back(cell.nodes);
      cell_theta_.push_back(polar_angle(rim.mesh.nodes[cell.nodes[0]]));
    }
    cell_u_.resize(centre_stress_.empty() ? 0 : centre_stress_.front().cols());
    for (const Vec3& p : rim.mesh.nodes) theta_.push_back(polar_angle(p));
    return;
  }
  for (int e = 0; e < ring_.mesh.elements; ++e) {  // the end forces are linear in the DOFs
    const RingElementMatrices em = ring_element_matrices(ring_.mesh, e);
    Eigen::Matrix<double, 4, 6> map;
    for (int i = 0; i < 6; ++i) {
      double unit[6] = {};
      unit[i] = 1;
      const RingSectionForces f = ring_section_forces(ring_.mesh, e, unit);
      map.col(i) << f.axial[0], f.moment[0], f.axial[1], f.moment[1];
    }
    ends_.push_back(map);
    element_dofs_.push_back(
        {em.dofs[0], em.dofs[1], em.dofs[2], em.dofs[3], em.dofs[4], em.dofs[5]});
    theta_.push_back(ring_node_angle(ring_.mesh, e));
  }
}

RingPeaks RingPeakMonitor::peaks(const Vec& q) {
  if (ring_.reduced())
    x_.noalias() = ring_.basis->modes * q.segment(first_, ring_.retained_modes);
  else
    x_ = q.segment(first_, ring_.dof_count());
  RingPeaks p;
  if (ring_.is_solid()) {
    const int d = ring_.solid->dimension();
    for (std::size_t e = 0; e < centre_stress_.size(); ++e) {
      for (std::size_t i = 0; i < cell_nodes_[e].size(); ++i)
        cell_u_.segment(d * static_cast<int>(i), d) = x_.segment(d * cell_nodes_[e][i], d);
      cell_stress_.noalias() = centre_stress_[e] * cell_u_;
      const double vm = von_mises(cell_stress_);
      if (vm > p.stress) p.stress = vm, p.stress_angle = cell_theta_[e];
    }
    for (std::size_t j = 0; j < theta_.size(); ++j) {
      const double ur =
          std::abs(std::cos(theta_[j]) * x_(d * j) + std::sin(theta_[j]) * x_(d * j + 1));
      if (ur > p.radial) p.radial = ur, p.radial_angle = theta_[j];
    }
    return p;
  }
  const RingSection& s = ring_.mesh.section;
  for (std::size_t e = 0; e < ends_.size(); ++e) {
    Eigen::Matrix<double, 6, 1> qe;
    for (int i = 0; i < 6; ++i) qe(i) = x_(element_dofs_[e][i]);
    const Eigen::Vector4d f = ends_[e] * qe;
    for (int k = 0; k < 2; ++k) {
      const double stress =
          std::abs(f(2 * k)) / s.area + std::abs(f(2 * k + 1)) * s.extreme_fibre / s.inertia;
      const double angle = theta_[(e + k) % theta_.size()];
      if (stress > p.stress) p.stress = stress, p.stress_angle = angle;
    }
    const double w = std::abs(x_(3 * static_cast<int>(e)));
    if (w > p.radial) p.radial = w, p.radial_angle = theta_[e];
  }
  return p;
}

output::RingShape ring_shape(const GearSystem& system, int r) {
  const FlexibleRing& ring = system.model().flexible_rings[r];
  output::RingShape s;
  s.name = system.model().bodies[ring.body].name;
  if (ring.is_solid()) {  // the mesh itself
    const SolidRim& rim = *ring.solid;
    s.points = rim.mesh.nodes;
    for (const int c : rim.cells)
      s.cells.push_back(rim.mesh.cells[static_cast<std::size_t>(c)].nodes);
    return s;
  }
  // A beam rim: quads across the depth, points 2 j (inner fibre) and 2 j + 1 (outer).
  const int N = ring.mesh.elements;
  const double half = ring.mesh.section.extreme_fibre;
  for (int j = 0; j < N; ++j) {
    const double t = ring_node_angle(ring.mesh, j);
    for (const double r_side : {ring.mesh.radius - half, ring.mesh.radius + half})
      s.points.emplace_back(r_side * std::cos(t), r_side * std::sin(t), 0.0);
  }
  for (int e = 0; e < N; ++e) {
    const int a = e, b = (e + 1) % N;
    s.cells.push_back({2 * a, 2 * b, 2 * b + 1, 2 * a + 1});
  }
  return s;
}

output::RingState ring_state(const GearSystem& system, int r, const Vec& q) {
  const FlexibleRing& ring = system.model().flexible_rings[r];
  output::RingState s;
  if (ring.is_solid()) {
    const SolidRim& rim = *ring.solid;
    const Vec x = ring_nodal_displacements(ring, system.dofs().ring_first(r), q);
    const int d = rim.dimension();
    for (std::size_t j = 0; j < rim.mesh.nodes.size(); ++j)
      s.displacement.emplace_back(x(d * j), x(d * j + 1), d == 3 ? x(d * j + 2) : 0.0);
    SolidRimResults res = solid_rim_results(system, r, q);
    s.cell_values = {{"strain_energy_density_J_per_m3", std::move(res.energy_density)},
                     {"von_mises_stress_Pa", std::move(res.von_mises)},
                     {"radial_stress_Pa", std::move(res.sigma_rr)},
                     {"hoop_stress_Pa", std::move(res.sigma_tt)},
                     {"shear_stress_Pa", std::move(res.tau_rt)}};
    if (d == 3) s.cell_values.push_back({"axial_stress_Pa", std::move(res.sigma_zz)});
    return s;
  }
  // A beam rim: a point of the section at offset o from the centre line moves by
  // w e_r + (u + psi o) e_theta (the section stays plane).
  RingNodeResults res = ring_node_results(system, r, q);
  const double half = ring.mesh.section.extreme_fibre;
  output::PointVectors rotation{"rotation_rad", {}};
  for (std::size_t j = 0; j < res.theta.size(); ++j) {
    const double c = std::cos(res.theta[j]), sn = std::sin(res.theta[j]);
    for (const double o : {-half, half}) {
      const double ut = res.u[j] + res.psi[j] * o;
      s.displacement.emplace_back(res.w[j] * c - ut * sn, res.w[j] * sn + ut * c, 0.0);
      rotation.values.emplace_back(0.0, 0.0, res.psi[j]);
    }
  }
  s.point_vectors.push_back(std::move(rotation));
  s.cell_values = {{"strain_energy_density_J_per_m3", std::move(res.element_energy_density)},
                   {"max_fibre_stress_Pa", std::move(res.element_stress)},
                   {"hoop_force_N", std::move(res.element_axial)},
                   {"bending_moment_Nm", std::move(res.element_moment)}};
  return s;
}

namespace {

nlohmann::json write_solid_table(const GearSystem& system, int r, const Vec& q,
                                 const std::string& path) {
  const FlexibleRing& ring = system.model().flexible_rings[r];
  const SolidRim& rim = *ring.solid;
  const Vec x = ring_nodal_displacements(ring, system.dofs().ring_first(r), q);
  const SolidRimResults res = solid_rim_results(system, r, q);
  std::vector<double> node_stress(rim.mesh.nodes.size(), 0.0);  // the largest adjacent cell's
  for (std::size_t e = 0; e < rim.cells.size(); ++e)
    for (const int n : rim.mesh.cells[static_cast<std::size_t>(rim.cells[e])].nodes)
      node_stress[n] = std::max(node_stress[n], res.von_mises[e]);
  const int d = rim.dimension();
  std::vector<std::string> columns{"node", "x_m",      "y_m",          "theta_deg",          "ux_m",
                                   "uy_m", "radial_m", "tangential_m", "von_mises_stress_Pa"};
  if (d == 3)
    columns.insert(columns.begin() + 3, "z_m"), columns.insert(columns.begin() + 7, "uz_m");
  output::CsvWriter csv(path, columns);
  for (int j = 0; j < static_cast<int>(rim.mesh.nodes.size()); ++j) {
    const Vec3& p = rim.mesh.nodes[j];
    const auto [ur, ut] = polar(rim, x, j);
    if (d == 3)
      csv.row({std::to_string(j)}, {p.x(), p.y(), p.z(), polar_angle(p) * 180 / kPi, x(3 * j),
                                    x(3 * j + 1), x(3 * j + 2), ur, ut, node_stress[j]});
    else
      csv.row({std::to_string(j)}, {p.x(), p.y(), polar_angle(p) * 180 / kPi, x(2 * j),
                                    x(2 * j + 1), ur, ut, node_stress[j]});
  }
  csv.close();
  const RingPeaks pk = solid_peaks(rim, res, x);
  return {{"body", system.model().bodies[ring.body].name},
          {"rim", rim.is_3d() ? "solid" : "plane_stress"},
          {"max_von_mises_stress_Pa", pk.stress},
          {"max_von_mises_stress_angle_deg", pk.stress_angle * 180 / kPi},
          {"max_radial_deflection_m", pk.radial},
          {"max_radial_deflection_angle_deg", pk.radial_angle * 180 / kPi}};
}

}  // namespace

nlohmann::json write_ring_table(const GearSystem& system, int r, const Vec& q,
                                const std::string& path) {
  if (system.model().flexible_rings[r].is_solid()) return write_solid_table(system, r, q, path);
  const RingNodeResults res = ring_node_results(system, r, q);
  output::CsvWriter csv(path, {"node", "theta_deg", "w_m", "u_m", "psi_rad", "hoop_force_N",
                               "bending_moment_Nm", "max_fibre_stress_Pa"});
  const int N = static_cast<int>(res.theta.size());
  int worst = 0, far = 0;
  for (int j = 0; j < N; ++j) {
    csv.row({std::to_string(j)}, {res.theta[j] * 180 / kPi, res.w[j], res.u[j], res.psi[j],
                                  res.axial[j], res.moment[j], res.stress[j]});
    if (res.stress[j] > res.stress[worst]) worst = j;
    if (std::abs(res.w[j]) > std::abs(res.w[far])) far = j;
  }
  csv.close();
  return {{"body", system.model().bodies[system.model().flexible_rings[r].body].name},
          {"rim", "beam"},
          {"max_fibre_stress_Pa", res.stress[worst]},
          {"max_fibre_stress_angle_deg", res.theta[worst] * 180 / kPi},
          {"max_radial_deflection_m", std::abs(res.w[far])},
          {"max_radial_deflection_angle_deg", res.theta[far] * 180 / kPi}};
}

}  // namespace hygear
