#include "geometry/iso6336_dynamic_factor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/types.hpp"
#include "geometry/iso_units.hpp"

namespace hygear::geometry {

namespace {

using iso::kMPa;
using iso::kNPerMm;
using iso::kUm;

/// Negated comparisons so that NaN is rejected too.
void require_positive(double value, const char* name) {
  if (!(value > 0 && std::isfinite(value)))
    iso::fail(4, name, " must be finite and positive (got ", value, ")");
}

void require_non_negative(double value, const char* name) {
  if (!(value >= 0 && std::isfinite(value)))
    iso::fail(4, name, " must be finite and not negative (got ", value, ")");
}

void require_material(const GearMaterial& m, const char* which) {
  if (!(m.sigma_hlim > 0 && std::isfinite(m.sigma_hlim)))
    iso::fail(4, "sigma_Hlim of the ", which, " must be finite and positive (got ", m.sigma_hlim,
              " Pa)");
}

/// y_alpha of one gear, eqs (77)-(79): a factor times f, f capped where the speed band says.
double running_in_one(double f, const GearMaterial& m, double v) {
  const double cap = v > 10 ? 40 * kUm : v > 5 ? 80 * kUm : std::numeric_limits<double>::infinity();
  switch (m.group) {
    case RunningInMaterial::Steel:
      return 160 * kMPa / m.sigma_hlim * std::min(f, cap);  // (77), cap 12800/sigma_Hlim um
    case RunningInMaterial::CastIron:
      return 0.275 * std::min(f, cap);  // (78), caps 22 um and 11 um
    case RunningInMaterial::Hardened:
      return 0.075 * std::min(f, 40 * kUm);  // (79), cap 3 um at all speeds
  }
  return 0;
}

/// Table 8: C_v1..C_v6 for 1 < eps <= 2 and eps > 2, C_v7 in three bands.
std::array<double, 7> table8(double eps) {
  std::array<double, 7> c{0.32, 0.34, 0.23, 0.90, 0.47, 0.47, 0.75};
  if (eps > 2) {
    c[1] = 0.57 / (eps - 0.3);
    c[2] = 0.096 / (eps - 1.56);
    c[3] = (0.57 - 0.05 * eps) / (eps - 1.44);
    c[5] = 0.12 / (eps - 1.74);
  }
  if (eps > 2.5)
    c[6] = 1.0;
  else if (eps > 1.5)
    c[6] = 0.125 * std::sin(kPi * (eps - 2)) + 0.875;
  return c;
}

void validate(const DynamicFactorInput& in) {
  if (in.z1 < 1) iso::fail(4, "pinion teeth z1 must be positive (got ", in.z1, ")");
  if (in.z2 < in.z1)
    iso::fail(4, "z2 = ", in.z2, " must be at least z1 = ", in.z1,
              " (z1 is the pinion, fewer teeth)");
  require_positive(in.normal_module, "normal module m_n [m]");
  if (!(std::abs(in.helix_angle) < kPi / 2))
    iso::fail(4, "helix angle must be finite and below 90 deg (got ", in.helix_angle, " rad)");
  require_positive(in.face_width, "face width b [m]");
  require_non_negative(in.pinion_speed, "pinion speed n1 [rpm]");
  require_positive(in.tangential_force, "tangential force F_t [N]");
  require_positive(in.application_factor, "application factor K_A");
  require_positive(in.mesh_load_factor, "mesh load factor K_gamma");
  require_positive(in.single_stiffness, "single stiffness c' [N/m^2]");
  require_positive(in.mesh_stiffness, "mesh stiffness c_gamma_alpha [N/m^2]");
  require_positive(in.reduced_mass, "reduced mass m_red [kg/m]");
  if (!(in.total_contact_ratio > 1 && std::isfinite(in.total_contact_ratio)))
    iso::fail(4, "total contact ratio epsilon_gamma must exceed 1 (got ", in.total_contact_ratio,
              ")");
  require_non_negative(in.base_pitch_deviation, "base pitch deviation f_pb [m]");
  require_non_negative(in.profile_form_deviation, "profile form deviation f_falpha [m]");
  if (in.tip_relief) require_non_negative(*in.tip_relief, "tip relief C_a [m]");
  if (in.running_in_pitch) require_non_negative(*in.running_in_pitch, "running-in y_p [m]");
  if (in.running_in_profile) require_non_negative(*in.running_in_profile, "running-in y_f [m]");
  const bool need_materials = !in.tip_relief || !in.running_in_pitch || !in.running_in_profile;
  if (need_materials && !in.materials)
    iso::fail(
        4, "materials are needed for the ", !in.tip_relief ? "running-in tip relief C_ay" : "",
        !in.tip_relief && (!in.running_in_pitch || !in.running_in_profile) ? " and the " : "",
        !in.running_in_pitch || !in.running_in_profile ? "running-in allowances y_p, y_f" : "",
        " (or give them)");
  if (in.materials) {
    require_material((*in.materials)[0], "pinion");
    require_material((*in.materials)[1], "wheel");
  }
}

}  // namespace

double running_in_allowance(double deviation, const GearMaterial& pinion, const GearMaterial& wheel,
                            double pitch_line_velocity) {
  require_non_negative(deviation, "deviation [m]");
  require_non_negative(pitch_line_velocity, "pitch line velocity [m/s]");
  require_material(pinion, "pinion");
  require_material(wheel, "wheel");
  return 0.5 * (running_in_one(deviation, pinion, pitch_line_velocity) +
                running_in_one(deviation, wheel, pitch_line_velocity));  // (80)
}

double running_in_tip_relief(const GearMaterial& pinion, const GearMaterial& wheel) {
  require_material(pinion, "pinion");
  require_material(wheel, "wheel");
  const auto c_ay = [](double sigma) {
    const double s = sigma / kMPa / 97 - 18.45;
    return (s * s / 18 + 1.5) * kUm;
  };
  return 0.5 * (c_ay(pinion.sigma_hlim) + c_ay(wheel.sigma_hlim));
}

double equivalent_mass(double mean_diameter, double base_diameter, double bore_ratio,
                       double density) {
  require_positive(mean_diameter, "mean diameter d_m [m]");
  require_positive(base_diameter, "base diameter d_b [m]");
  require_positive(density, "density [kg/m^3]");
  if (!(bore_ratio >= 0 && bore_ratio < 1))
    iso::fail(4, "bore ratio q = d_i/d_m must lie in [0, 1) (got ", bore_ratio, ")");
  const double dm2 = mean_diameter * mean_diameter;
  const double q2 = bore_ratio * bore_ratio;
  return kPi / 8 * dm2 * dm2 / (base_diameter * base_diameter) * (1 - q2 * q2) * density;
}

double reduced_mass(double m1, double m2) {
  require_positive(m1, "equivalent mass m1* [kg/m]");
  require_positive(m2, "equivalent mass m2* [kg/m]");
  return m1 * m2 / (m1 + m2);  // (7)
}

double reduced_mass_from_inertias(double inertia1, double base_radius1, double inertia2,
                                  double base_radius2) {
  require_positive(inertia1, "polar inertia per face width J1* [kg m]");
  require_positive(inertia2, "polar inertia per face width J2* [kg m]");
  require_positive(base_radius1, "base radius r_b1 [m]");
  require_positive(base_radius2, "base radius r_b2 [m]");
  // (8): m* = J*/r_b^2, then (7).
  return reduced_mass(inertia1 / (base_radius1 * base_radius1),
                      inertia2 / (base_radius2 * base_radius2));
}

double reduced_mass_external_pair(double mean_diameter1, double base_diameter1, double q1,
                                  double density1, double q2, double density2, double u) {
  require_positive(u, "gear ratio u");
  require_positive(density2, "wheel density [kg/m^3]");
  if (!(q2 >= 0 && q2 < 1)) iso::fail(4, "wheel bore ratio q2 must lie in [0, 1) (got ", q2, ")");
  // m1* = pi/8 d_m1^4/d_b1^2 (1 - q1^4) rho1; the wheel's term of (30) is u^2 (1 - q2^4) rho2
  // times the same geometry, so (30) = (7) with m2* = m1* u^2 (1 - q2^4) rho2 / ((1 - q1^4) rho1).
  const double m1 = equivalent_mass(mean_diameter1, base_diameter1, q1, density1);
  const double q1sq = q1 * q1, q2sq = q2 * q2;
  const double m2 = m1 * u * u * (1 - q2sq * q2sq) * density2 / ((1 - q1sq * q1sq) * density1);
  return reduced_mass(m1, m2);
}

PlanetaryReducedMasses planetary_reduced_masses(double sun_mass, double planet_mass, int planets) {
  require_positive(sun_mass, "sun equivalent mass m*_sun [kg/m]");
  require_positive(planet_mass, "planet equivalent mass m*_pla [kg/m]");
  if (planets < 1) iso::fail(4, "number of planets must be positive (got ", planets, ")");
  return {planet_mass * sun_mass / (planets * planet_mass + sun_mass), planet_mass};  // (23), (24)
}

DynamicFactorResult dynamic_factor(const DynamicFactorInput& in) {
  validate(in);
  DynamicFactorResult r;
  const double z1 = in.z1, u = double(in.z2) / in.z1, b = in.face_width;

  // Pitch line velocity and the applicability parameter of 6.4.2.
  const double d1 = z1 * in.normal_module / std::cos(in.helix_angle);
  r.pitch_line_velocity = kPi * d1 * in.pinion_speed / 60;
  r.speed_parameter = r.pitch_line_velocity * z1 / 100 * std::sqrt(u * u / (1 + u * u));
  r.method_b_recommended = r.speed_parameter >= 3;

  // (6), (9): n_E1 = 30/(pi z1) sqrt(c_gamma_alpha/m_red) in SI (the standard's 30 000 carries
  // N/(mm um) and kg/mm).
  r.resonance_speed = 30 / (kPi * z1) * std::sqrt(in.mesh_stiffness / in.reduced_mass);
  r.resonance_ratio = in.pinion_speed / r.resonance_speed;
  const double N = r.resonance_ratio;

  // (10)-(12): lower limit of the main resonance range from the specific load.
  r.specific_load = in.tangential_force * in.application_factor * in.mesh_load_factor / b;
  const double w = r.specific_load;
  r.n_s = w < 100 * kNPerMm ? 0.5 + 0.35 * std::sqrt(w / (100 * kNPerMm)) : 0.85;

  // Running-in allowances and tip relief (6.5.4, 8.3.6, Table 8).
  const double v = r.pitch_line_velocity;
  const auto materials = in.materials.value_or(std::array<GearMaterial, 2>{});
  r.running_in_pitch = in.running_in_pitch ? *in.running_in_pitch
                                           : running_in_allowance(in.base_pitch_deviation,
                                                                  materials[0], materials[1], v);
  r.running_in_profile =
      in.running_in_profile
          ? *in.running_in_profile
          : running_in_allowance(in.profile_form_deviation, materials[0], materials[1], v);
  r.tip_relief = in.tip_relief ? *in.tip_relief : running_in_tip_relief(materials[0], materials[1]);
  const double f_pb_eff = in.base_pitch_deviation - r.running_in_pitch;      // (18)
  const double f_fa_eff = in.profile_form_deviation - r.running_in_profile;  // (19)
  if (f_pb_eff < 0)
    iso::fail(4, "running-in allowance y_p = ", r.running_in_pitch / kUm,
              " um exceeds f_pb = ", in.base_pitch_deviation / kUm, " um");
  if (f_fa_eff < 0)
    iso::fail(4, "running-in allowance y_f = ", r.running_in_profile / kUm,
              " um exceeds f_falpha = ", in.profile_form_deviation / kUm, " um");

  // (15)-(17); C_a stands for min(C_a1 + C_f2, C_a2 + C_f1) of the 2019 edition.
  const double cp = in.single_stiffness;
  r.b_p = cp * f_pb_eff / w;
  r.b_f = cp * f_fa_eff / w;
  r.b_k = std::abs(1 - cp * r.tip_relief / w);

  r.c_v = table8(in.total_contact_ratio);
  const auto& c = r.c_v;
  r.k = c[0] * r.b_p + c[1] * r.b_f + c[2] * r.b_k;                       // (14)
  const double kv_main = c[0] * r.b_p + c[1] * r.b_f + c[3] * r.b_k + 1;  // (20)
  const double kv_super = c[4] * r.b_p + c[5] * r.b_f + c[6];             // (21)
  if (N <= r.n_s) {
    r.range = DynamicRange::Subcritical;
    r.k_v_formula = N * r.k + 1;  // (13)
  } else if (N <= 1.15) {
    r.range = DynamicRange::MainResonance;
    r.k_v_formula = kv_main;
  } else if (N < 1.5) {
    r.range = DynamicRange::Intermediate;
    r.k_v_formula = kv_super + (kv_main - kv_super) / 0.35 * (1.5 - N);  // (22)
  } else {
    r.range = DynamicRange::Supercritical;
    r.k_v_formula = kv_super;
  }
  r.k_v = std::max(1.0, r.k_v_formula);
  return r;
}

}  // namespace hygear::geometry
