#include "modal/mode_classification.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace hygear {

namespace {

bool is_central(const Body& b) {
  return b.role == BodyRole::Sun || b.role == BodyRole::Ring || b.role == BodyRole::Carrier;
}

// All planets of the stage move alike in their own frames (rotational-mode signature).
bool planets_alike(const Model& model, const DofMap& dofs, const Mat& modes, int m, double tol) {
  const PlanetaryStage& st = model.stages[0];
  double scale = modes.col(m).cwiseAbs().maxCoeff();
  if (scale == 0) return true;
  for (Axis a : dofs.axes()) {
    const int ref = dofs.index(st.planets[0], a);
    for (std::size_t p = 1; p < st.planets.size(); ++p) {
      const int i = dofs.index(st.planets[p], a);
      if (ref >= 0 && i >= 0 && std::abs(modes(i, m) - modes(ref, m)) > tol * scale) return false;
    }
  }
  return true;
}

// Kinetic-energy-weighted parts of a mode (weights: the mass matrix diagonal).
struct Energies {
  double total = 0, outside = 0, central = 0, translation = 0, rotation = 0, lumped = 0;
  std::vector<double> harmonics;  ///< the FE rings' in-plane energy by circumferential |n|
  void add(const Energies& o) {
    total += o.total, outside += o.outside, central += o.central;
    translation += o.translation, rotation += o.rotation, lumped += o.lumped;
    for (std::size_t n = 0; n < o.harmonics.size(); ++n)
      add_harmonic(static_cast<int>(n), o.harmonics[n]);
  }
  void add_harmonic(int n, double energy) {
    if (harmonics.size() <= static_cast<std::size_t>(n)) harmonics.resize(n + 1, 0.0);
    harmonics[n] += energy;
  }
};

// An FE ring's share: its displacement's circumferential harmonics n, sorted by the planets'
// cyclic symmetry (Wu & Parker 2008, elastic ring): n = 0 (mod N) moves like a rotation of the
// ring, n = +-1 (mod N) like a translation; other harmonics are neither (planet and ring
// modes). A rigid ring's rotation is n = 0, its translation n = 1.
//
// A plane-stress or 3-D rim's nodes are not evenly spaced, so its harmonics are not
// orthogonal: first the rim's rigid in-plane motion is fitted (lumped masses m_j: mean
// translation, rotation about the centre of mass), which is n = 1 and n = 0 exactly; the
// remainder's harmonics are the mass-weighted sums X_n = sum_j m_j r_j e^(-i n theta_j) of its
// radial and tangential parts, energy |X_n|^2 / sum m_j for |n| <= half the outer nodes
// (Parseval on an even circle). A 3-D rim's axial motion counts in the total and the central
// members' energy only, as the rigid bodies' axial motion and tilts do.
void add_solid_ring(const FlexibleRing& ring, int first, int planets, const Vec& phi,
                    const Vec& mdiag, Energies& e) {
  const std::vector<Vec3>& x = ring.solid->mesh.nodes;
  const int count = static_cast<int>(x.size()), d = ring.solid->dimension();
  const int top = static_cast<int>(ring.solid->outer.nodes.size()) / 2;
  double mass = 0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), mean = Eigen::Vector2d::Zero();
  std::vector<double> m(count);
  for (int j = 0; j < count; ++j) {
    m[j] = mdiag(first + d * j), mass += m[j];
    const Eigen::Vector2d u = phi.segment<2>(first + d * j);
    centre += m[j] * x[j].head<2>(), mean += m[j] * u;
    const double energy = m[j] * phi.segment(first + d * j, d).squaredNorm();
    e.total += energy, e.central += energy;
  }
  centre /= mass, mean /= mass;
  double inertia = 0, moment = 0;
  for (int j = 0; j < count; ++j) {
    const Eigen::Vector2d r = x[j].head<2>() - centre, u = phi.segment<2>(first + d * j) - mean;
    inertia += m[j] * r.squaredNorm(), moment += m[j] * (r.x() * u.y() - r.y() * u.x());
  }
  const double omega = moment / inertia;
  e.translation += mass * mean.squaredNorm();
  if (planets == 1) e.rotation += mass * mean.squaredNorm();  // (every n is 0 mod 1)
  e.rotation += inertia * omega * omega;
  e.add_harmonic(1, mass * mean.squaredNorm());
  e.add_harmonic(0, inertia * omega * omega);
  std::vector<double> theta(count), xr(count), xt(count);
  for (int j = 0; j < count; ++j) {
    theta[j] = std::atan2(x[j].y(), x[j].x());
    const Eigen::Vector2d a = x[j].head<2>() - centre;
    const Eigen::Vector2d r =
        phi.segment<2>(first + d * j) - mean - omega * Eigen::Vector2d(-a.y(), a.x());
    const double c = std::cos(theta[j]), s = std::sin(theta[j]);
    xr[j] = c * r.x() + s * r.y(), xt[j] = -s * r.x() + c * r.y();
  }
  // X_n for n = 0..top by powers of e^(-i theta_j); X_-n is its conjugate (real x).
  std::vector<std::complex<double>> X(2 * (top + 1), 0.0);
  for (int j = 0; j < count; ++j) {
    const std::complex<double> step = std::polar(1.0, -theta[j]);
    std::complex<double> power = 1.0;
    for (int n = 0; n <= top; ++n, power *= step) {
      X[2 * n] += m[j] * xr[j] * power;
      X[2 * n + 1] += m[j] * xt[j] * power;
    }
  }
  for (int n = -top; n <= top; ++n) {
    const int k = std::abs(n);
    const double energy = (std::norm(X[2 * k]) + std::norm(X[2 * k + 1])) / mass;
    const int c = ((n % planets) + planets) % planets;
    if (c == 0) e.rotation += energy;
    if (c == 1 % planets || c == planets - 1) e.translation += energy;
    e.add_harmonic(k, energy);
  }
}

void add_ring(const Model& model, const DofMap& dofs, int r, const Vec& phi, const Vec& mdiag,
              Energies& e) {
  const FlexibleRing& ring = model.flexible_rings[r];
  const int nodes = ring.mesh.elements, first = dofs.ring_first(r);
  const int planets = model.stages.empty() ? 1 : static_cast<int>(model.stages[0].planets.size());
  if (ring.is_solid()) return add_solid_ring(ring, first, planets, phi, mdiag, e);
  const Vec nodal = ring_nodal_displacements(ring, first, phi);
  // Mass weights per node: the rim's rho A L and rho I L (lumped; a reduced ring has no nodal
  // mass diagonal).
  const RingSection& s = ring.mesh.section;
  const double length = 2 * kPi * ring.mesh.radius / nodes;
  const double weights[3] = {(s.density * s.area + s.added_mass_per_length) * length,
                             (s.density * s.area + s.added_mass_per_length) * length,
                             (s.density * s.inertia + s.added_inertia_per_length) * length};
  for (int k = 0; k < 3; ++k) {  // w, u, psi
    const double weight = weights[k];
    for (int n = 0; n < nodes; ++n) {
      double re = 0, im = 0;
      for (int j = 0; j < nodes; ++j) {
        const double t = 2 * kPi * n * j / nodes, x = nodal(3 * j + k);
        re += x * std::cos(t), im -= x * std::sin(t);
      }
      const double energy = weight * (re * re + im * im) / nodes;  // Parseval
      const int c = n % planets;
      e.total += energy, e.central += energy;
      if (c == 0) e.rotation += energy;
      if (c == 1 % planets || c == planets - 1) e.translation += energy;
      e.add_harmonic(std::min(n, nodes - n), energy);  // n and nodes - n are +-n
    }
  }
}

Energies mode_energies(const Model& model, const DofMap& dofs, const Vec& phi, const Vec& mdiag) {
  Energies e;
  for (int i = 0; i < dofs.lumped_size(); ++i) {
    const double x = mdiag(i) * phi(i) * phi(i);
    const Body& b = model.bodies[dofs.body_of(i)];
    const Axis a = dofs.axis_of(i);
    e.total += x, e.lumped += x;
    if (b.stage != 0) {
      e.outside += x;
      continue;
    }
    if (!is_central(b)) continue;
    e.central += x;
    if (a == Axis::X || a == Axis::Y) e.translation += x;
    if (a == Axis::RZ) e.rotation += x;  // axial motion and tilts may join either family
  }
  for (std::size_t r = 0; r < model.flexible_rings.size(); ++r)
    add_ring(model, dofs, static_cast<int>(r), phi, mdiag, e);
  return e;
}

}  // namespace

std::vector<ModeGroup> classify_modes(const Model& model, const DofMap& dofs, const Vec& freq,
                                      const Mat& modes, const SpMat& M, double degenerate_tol) {
  std::vector<ModeGroup> groups;
  for (int m = 0; m < freq.size(); ++m) {
    const double f = freq(m);
    if (!groups.empty()) {
      const double g = groups.back().frequency_hz;
      if (std::abs(f - g) <= degenerate_tol * std::max({std::abs(f), std::abs(g), 1e-3})) {
        groups.back().modes.push_back(m);
        continue;
      }
    }
    ModeGroup g;
    g.modes = {m};
    g.frequency_hz = f;
    g.type = "other";
    groups.push_back(g);
  }
  // Mass weights: the diagonal; on a plane-stress rim the row sums (lumped masses, whose first
  // moments are exact, so that a rigid motion of the rim has no spurious harmonics).
  Vec mdiag = Vec(M.diagonal());
  for (std::size_t r = 0; r < model.flexible_rings.size(); ++r)
    if (model.flexible_rings[r].is_solid()) {
      const int first = dofs.ring_first(static_cast<int>(r));
      const int count = model.flexible_rings[r].dof_count();
      mdiag.segment(first, count) = (M * Vec::Ones(M.cols())).segment(first, count);
    }
  if (model.stages.empty() && model.flexible_rings.empty()) return groups;
  const double tol = 1e-6;
  for (ModeGroup& g : groups) {
    Energies e;
    double sum = 0;
    for (int m : g.modes) {
      e.add(mode_energies(model, dofs, modes.col(m), mdiag));
      sum += freq(m);
    }
    g.frequency_hz = sum / g.modes.size();
    if (!(e.total > 0)) continue;
    const double share = 1 / e.total;
    double ring = 0;
    for (std::size_t n = 0; n < e.harmonics.size(); ++n) {
      ring += e.harmonics[n];
      if (g.ring_harmonic < 0 || e.harmonics[n] > e.harmonics[g.ring_harmonic])
        g.ring_harmonic = static_cast<int>(n);
    }
    if (ring > 0) {
      g.ring_harmonic_share = e.harmonics[g.ring_harmonic] / ring;
      g.ring_share = ring * share;
      for (double x : e.harmonics) g.ring_harmonic_shares.push_back(x / ring);
    } else {
      g.ring_harmonic = -1;
    }
    if (!model.flexible_rings.empty() && e.lumped * share < tol && g.frequency_hz > 1e-3)
      g.type = "ring";  // the gears stand still: a purely-ring mode
    else if (e.outside * share > tol || model.stages.empty())
      continue;  // stays "other"
    else if (e.central * share < tol)
      g.type = "planet";
    else if (e.translation * share < tol && g.modes.size() == 1 &&
             planets_alike(model, dofs, modes, g.modes[0], 1e-4))
      g.type = "rotational";
    else if (e.rotation * share < tol && g.modes.size() == 2)
      g.type = "translational";
  }
  return groups;
}

}  // namespace hygear
