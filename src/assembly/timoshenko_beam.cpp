#include "assembly/timoshenko_beam.hpp"

#include <cmath>

#include "model/ring_fe.hpp"

namespace hygear {

namespace {
struct SectionProps {
  double area, inertia, polar;  // A, I (bending), J (polar)
};
SectionProps section_props(const BeamSection& s) {
  const double ro = s.outer_diameter / 2, ri = s.inner_diameter / 2;
  const double area = kPi * (ro * ro - ri * ri);
  const double inertia = kPi / 4 * (std::pow(ro, 4) - std::pow(ri, 4));
  return {area, inertia, 2 * inertia};
}
}  // namespace

Mat12 timoshenko_beam_stiffness(const BeamSection& s) {
  const SectionProps p = section_props(s);
  const double L = s.length, E = s.youngs_modulus, G = s.shear_modulus;
  const double nu = E / (2 * G) - 1;
  const double kappa = cowper_hollow_circle(nu, s.inner_diameter / s.outer_diameter);
  const double phi = 12 * E * p.inertia / (kappa * G * p.area * L * L);
  const double b = E * p.inertia / ((1 + phi) * L * L * L);

  // Planar bending block on (v1, slope1, v2, slope2).
  Eigen::Matrix4d kb;
  kb << 12, 6 * L, -12, 6 * L,                              //
      6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L,  //
      -12, -6 * L, 12, -6 * L,                              //
      6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L;
  kb *= b;

  Mat12 k = Mat12::Zero();
  auto add_plane = [&](int v, int r, double slope_sign) {
    const int idx[4] = {v, r, v + 6, r + 6};
    const double sgn[4] = {1, slope_sign, 1, slope_sign};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) k(idx[i], idx[j]) += sgn[i] * sgn[j] * kb(i, j);
  };
  add_plane(0, 4, +1.0);  // x with ry
  add_plane(1, 3, -1.0);  // y with rx
  const double ka = E * p.area / L, kt = G * p.polar / L;
  const int ax[2] = {2, 8}, tz[2] = {5, 11};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double sgn = i == j ? 1.0 : -1.0;
      k(ax[i], ax[j]) += sgn * ka;
      k(tz[i], tz[j]) += sgn * kt;
    }
  return k;
}

double beam_mass(const BeamSection& s) {
  return s.density * section_props(s).area * s.length;
}

Mat12 lumped_beam_mass(const BeamSection& s) {
  const SectionProps p = section_props(s);
  const double m = beam_mass(s) / 2;  // per node
  const double jp = s.density * p.polar * s.length / 2;
  const double jt = s.density * p.inertia * s.length / 2;
  Mat12 mm = Mat12::Zero();
  for (int node = 0; node < 2; ++node) {
    const int o = 6 * node;
    mm(o, o) = mm(o + 1, o + 1) = mm(o + 2, o + 2) = m;
    mm(o + 3, o + 3) = mm(o + 4, o + 4) = jt;
    mm(o + 5, o + 5) = jp;
  }
  return mm;
}

}  // namespace hygear
