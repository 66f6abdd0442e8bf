// ISO 6336-1 method B dynamic factor: the ISO/TR 6336-30 example 1 value, hand-computed cases in
// every speed range, the standard's limits and boundaries, and bad input.
#include <catch2/catch.hpp>

#include "core/types.hpp"

#include "geometry/iso_units.hpp"

#include <cmath>
#include <limits>

#include "geometry/gear_pair.hpp"
#include "geometry/iso1328_tolerances.hpp"
#include "geometry/iso6336_dynamic_factor.hpp"

using namespace hygear::geometry;
using Catch::Contains;

using hygear::kDeg;
using hygear::kPi;
using hygear::geometry::iso::kUm;

namespace {

constexpr double kNPerMmUm = 1e9;  // 1 N/(mm um) in N/m^2

/// A case whose numbers are easy by hand: z1 = 20, m_n = 5 mm, spur (d1 = 0.1 m), b = 0.1 m,
/// c' = 14, c_gamma_alpha = 20 N/(mm um), m_red = 50 kg/m (0.05 kg/mm), eps_gamma = 1.8,
/// F_t = 50 kN (500 N/mm), f_pb = 10 um, y_p = 1 um, f_falpha = 8 um, y_f = 0.5 um, C_a = 20 um.
/// n_E1 = 30/(pi 20) sqrt(20e9/50) = 600000/(20 pi) = 9549.2966 rpm (eq 6).
/// B_p = 14e9 9e-6/5e5 = 0.252, B_f = 14e9 7.5e-6/5e5 = 0.21, B_k = |1 - 14e9 20e-6/5e5| = 0.44.
/// Table 8 (eps_gamma <= 2): C_v = 0.32, 0.34, 0.23, 0.90, 0.47, 0.47 and
/// C_v7 = 0.125 sin(-0.2 pi) + 0.875 = 0.8015268.
/// K = 0.08064 + 0.0714 + 0.1012 = 0.25324 (eq 14); main (eq 20): 0.15204 + 0.396 + 1 = 1.54804;
/// supercritical (eq 21): 0.11844 + 0.0987 + 0.8015268 = 1.0186668.
DynamicFactorInput hand_case() {
  DynamicFactorInput in;
  in.z1 = 20;
  in.z2 = 60;
  in.normal_module = 5e-3;
  in.face_width = 0.1;
  in.tangential_force = 50e3;
  in.single_stiffness = 14 * kNPerMmUm;
  in.mesh_stiffness = 20 * kNPerMmUm;
  in.reduced_mass = 50;
  in.total_contact_ratio = 1.8;
  in.base_pitch_deviation = 10 * kUm;
  in.profile_form_deviation = 8 * kUm;
  in.running_in_pitch = 1 * kUm;
  in.running_in_profile = 0.5 * kUm;
  in.tip_relief = 20 * kUm;
  return in;
}

constexpr double kResonance = 600000 / (20 * kPi);  // n_E1 of hand_case [rpm]

DynamicFactorResult at_ratio(DynamicFactorInput in, double n) {
  in.pinion_speed = n * kResonance;
  return dynamic_factor(in);
}

}  // namespace

TEST_CASE("ISO/TR 6336-30 example 1: K_v = 1.003", "[geometry][iso6336][kv]") {
  // Source of the expected numbers: the reference column of MATISO_6336.example_01 in
  // gfsReboucas/Drivetrain (MATLAB, file MATISO_6336.m), which tabulates ISO/TR 6336-30:2017
  // example 1: c'_th = 17.85584, c' = 12.37047, c_gamma_alpha = 17.46485 N/(mm um),
  // F_t = 127 352 N, v = 2.664 m/s, K_v = 1.003 (ISO/TR 6336-30:2022 Annex A gives v = 2.664 20
  // m/s for the same example, as quoted in another public implementation). The inputs are that
  // file's: m_n = 8 mm, z = 17/103, alpha_n = 20 deg, beta = 15.8 deg, b = 100 mm, x = 0.145/0,
  // a_w = 500 mm, tolerance class 5, T1 = 9 kNm at n1 = 360 rpm, K_A = 1, C_a = 70 um.
  // Ours (not stated there): basic rack h_fP = 1.4 m_n (it reproduces c' to all 7 digits),
  // f_pb = f_pT cos(alpha_t) and f_falpha of the wheel (ISO 1328-1:2013 class 5), case-hardened
  // running-in (eq 79), solid steel blanks of 7830 kg/m^3 with nominal root diameters in
  // eq (30). With N = 0.04 the result moves by 1e-4 only for a 3 % change of K, so the printed
  // 1.003 (+-0.0005) checks the chain rather than each choice.
  GearPairInput gp;
  gp.z1 = 17;
  gp.z2 = 103;
  gp.normal_module = 8e-3;
  gp.pressure_angle = 20 * kDeg;
  gp.helix_angle = 15.8 * kDeg;
  gp.face_width = 0.1;
  gp.x1 = 0.145;
  gp.center_distance = 0.5;
  gp.dedendum_coefficient = 1.4;
  const auto g = gear_pair_geometry(gp);
  CHECK(g.theoretical_single_stiffness / kNPerMmUm == Approx(17.85584).margin(0.5e-5));
  CHECK(g.single_stiffness / kNPerMmUm == Approx(12.37047).margin(0.5e-5));
  // Our epsilon_alpha (tips without shortening) gives c_gamma_alpha 1.3e-4 above the TR's.
  CHECK(g.mesh_stiffness_per_width / kNPerMmUm == Approx(17.46485).epsilon(2e-4));

  const double d1 = 2 * g.reference_radius1, d2 = 2 * g.reference_radius2;
  const double torque = 9e3, n1 = 360;
  const auto t2 = iso1328_tolerances(5, d2, gp.normal_module, gp.face_width);
  CHECK(t2.single_pitch / kUm == Approx(9.0));  // 0.856 + 3.2 + 5 = 9.06 -> 9.0
  CHECK(t2.profile_form / kUm == Approx(9.5));  // 0.55 8 + 5 = 9.4 -> 9.5

  const double d_a1 = 2 * g.tip_radius1;
  const double d_f1 = d1 - 2 * gp.normal_module * (1.4 - gp.x1);
  DynamicFactorInput in;
  in.z1 = gp.z1;
  in.z2 = gp.z2;
  in.normal_module = gp.normal_module;
  in.helix_angle = gp.helix_angle;
  in.face_width = gp.face_width;
  in.pinion_speed = n1;
  in.tangential_force = 2 * torque / d1;
  in.single_stiffness = 12.37047 * kNPerMmUm;
  in.mesh_stiffness = 17.46485 * kNPerMmUm;
  in.reduced_mass = reduced_mass_external_pair((d_a1 + d_f1) / 2, 2 * g.base_radius1, 0, 7830, 0,
                                               7830, double(gp.z2) / gp.z1);
  in.total_contact_ratio = g.total_contact_ratio;
  in.base_pitch_deviation = base_pitch_deviation(t2.single_pitch, g.transverse_pressure_angle);
  in.profile_form_deviation = t2.profile_form;
  in.tip_relief = 70 * kUm;
  const GearMaterial eh{RunningInMaterial::Hardened, 1500e6};
  in.materials = {{eh, eh}};
  const auto r = dynamic_factor(in);

  CHECK(in.tangential_force == Approx(127352).margin(0.5));       // TR: 127 352 N
  CHECK(r.pitch_line_velocity == Approx(2.6642).margin(0.5e-4));  // TR: 2.664 20 m/s
  CHECK(r.range == DynamicRange::Subcritical);
  CHECK(r.resonance_ratio == Approx(0.0396).margin(1e-4));  // ours: n_E1 = 9092 rpm
  CHECK(r.k_v == Approx(1.003).margin(0.0005));             // TR: 1.003
  CHECK_FALSE(r.method_b_recommended);  // (v z1/100) sqrt(u^2/(1+u^2)) = 0.447 m/s < 3 m/s
}

TEST_CASE("hand-computed K_v in each speed range", "[geometry][iso6336][kv]") {
  const auto in = hand_case();
  const auto sub = at_ratio(in, 0.5);
  CHECK(sub.resonance_speed == Approx(9549.2966).epsilon(1e-8));
  CHECK(sub.resonance_ratio == Approx(0.5).epsilon(1e-12));
  CHECK(sub.n_s == 0.85);  // 500 N/mm >= 100 N/mm: eq (12)
  CHECK(sub.range == DynamicRange::Subcritical);
  CHECK(sub.b_p == Approx(0.252).epsilon(1e-12));
  CHECK(sub.b_f == Approx(0.21).epsilon(1e-12));
  CHECK(sub.b_k == Approx(0.44).epsilon(1e-12));
  CHECK(sub.c_v[6] == Approx(0.8015268).epsilon(1e-7));
  CHECK(sub.k == Approx(0.25324).epsilon(1e-12));
  CHECK(sub.k_v == Approx(1.12662).epsilon(1e-12));  // 1 + 0.5 K

  const auto main = at_ratio(in, 1.0);
  CHECK(main.range == DynamicRange::MainResonance);
  CHECK(main.k_v == Approx(1.54804).epsilon(1e-12));

  // (22) at N = 1.3: 1.0186668 + (1.54804 - 1.0186668) / 0.35 * 0.2 = 1.3211658.
  const auto mid = at_ratio(in, 1.3);
  CHECK(mid.range == DynamicRange::Intermediate);
  CHECK(mid.k_v == Approx(1.3211658).epsilon(1e-7));

  const auto super = at_ratio(in, 2.0);
  CHECK(super.range == DynamicRange::Supercritical);
  CHECK(super.k_v == Approx(1.0186668).epsilon(1e-7));
}

TEST_CASE("Table 8 for eps_gamma > 2.5", "[geometry][iso6336][kv]") {
  auto in = hand_case();
  in.total_contact_ratio = 3.0;
  const auto r = at_ratio(in, 0.5);
  // C_v2 = 0.57/2.7, C_v3 = 0.096/1.44, C_v4 = 0.42/1.56, C_v6 = 0.12/1.26, C_v7 = 1.
  CHECK(r.c_v[0] == 0.32);
  CHECK(r.c_v[1] == Approx(0.2111111).epsilon(1e-6));
  CHECK(r.c_v[2] == Approx(0.0666667).epsilon(1e-6));
  CHECK(r.c_v[3] == Approx(0.2692308).epsilon(1e-6));
  CHECK(r.c_v[4] == 0.47);
  CHECK(r.c_v[5] == Approx(0.0952381).epsilon(1e-6));
  CHECK(r.c_v[6] == 1.0);
}

TEST_CASE("N -> 0 gives K_v -> 1", "[geometry][iso6336][kv]") {
  const auto r = at_ratio(hand_case(), 1e-9);
  CHECK(r.k_v_formula == Approx(1.0).margin(1e-9));
  CHECK(at_ratio(hand_case(), 0).k_v == 1.0);
}

TEST_CASE("K_v is continuous at N = 1.15 and N = 1.5 and jumps at N_S", "[geometry][iso6336][kv]") {
  const auto in = hand_case();
  const double e = 1e-9;
  for (double n : {1.15, 1.5}) {
    INFO("N = " << n);
    CHECK(at_ratio(in, n - e).k_v == Approx(at_ratio(in, n + e).k_v).epsilon(1e-7));
  }
  // At N_S = 0.85 the standard switches from eq (13) to eq (20): 1.215254 -> 1.54804.
  CHECK(at_ratio(in, 0.85 - e).k_v == Approx(1 + 0.85 * 0.25324).epsilon(1e-7));
  CHECK(at_ratio(in, 0.85 + e).k_v == Approx(1.54804).epsilon(1e-7));
}

TEST_CASE("low specific load lowers N_S", "[geometry][iso6336][kv]") {
  auto in = hand_case();
  in.tangential_force = 2000;  // 20 N/mm: N_S = 0.5 + 0.35 sqrt(0.2) = 0.6565248 (eq 11)
  in.tip_relief = 0.5 * kUm;
  CHECK(at_ratio(in, 0.6).n_s == Approx(0.6565248).epsilon(1e-7));
  CHECK(at_ratio(in, 0.65).range == DynamicRange::Subcritical);
  CHECK(at_ratio(in, 0.66).range == DynamicRange::MainResonance);
  in.application_factor = 5;  // 100 N/mm: eq (11) and eq (12) meet at 0.85
  CHECK(at_ratio(in, 0.6).n_s == Approx(0.85).epsilon(1e-12));
  in.application_factor = 6;
  CHECK(at_ratio(in, 0.6).n_s == 0.85);
  // K_gamma enters the specific load like K_A (2019 edition).
  in.application_factor = 3;
  in.mesh_load_factor = 2;
  CHECK(at_ratio(in, 0.6).n_s == 0.85);
  in.mesh_load_factor = 1;
  CHECK(at_ratio(in, 0.6).n_s < 0.85);
}

TEST_CASE("K_v grows with the base pitch deviation in every range", "[geometry][iso6336][kv]") {
  for (double n : {0.5, 1.0, 1.3, 2.0}) {
    INFO("N = " << n);
    auto in = hand_case();
    double previous = 0;
    for (double f = 1; f <= 40; f += 3) {
      in.base_pitch_deviation = f * kUm;
      const double kv = at_ratio(in, n).k_v_formula;
      CHECK(kv > previous);
      previous = kv;
    }
  }
}

TEST_CASE("K_v below 1 is raised to 1", "[geometry][iso6336][kv]") {
  auto in = hand_case();
  in.total_contact_ratio = 1.4;  // C_v7 = 0.75
  in.base_pitch_deviation = 1 * kUm;
  in.profile_form_deviation = 0.5 * kUm;
  const auto r = at_ratio(in, 2.0);
  // 0.47 (14e9 0e-6 / 5e5) + 0.47 0 + 0.75 = 0.75
  CHECK(r.k_v_formula == Approx(0.75).epsilon(1e-12));
  CHECK(r.k_v == 1.0);
}

TEST_CASE("running-in allowances and tip relief from materials", "[geometry][iso6336][kv]") {
  const GearMaterial st{RunningInMaterial::Steel, 1500e6};
  const GearMaterial gg{RunningInMaterial::CastIron, 500e6};
  const GearMaterial eh{RunningInMaterial::Hardened, 1500e6};
  // (77): 160/1500 20 um = 2.1333 um; above 10 m/s f is capped at 40 um: 4.2667 um.
  CHECK(running_in_allowance(20 * kUm, st, st, 3) / kUm == Approx(2.1333333).epsilon(1e-7));
  CHECK(running_in_allowance(60 * kUm, st, st, 12) / kUm == Approx(4.2666667).epsilon(1e-7));
  CHECK(running_in_allowance(100 * kUm, st, st, 3) / kUm == Approx(10.666667).epsilon(1e-7));
  // (78): 0.275 f, 22 um at most for 5 < v <= 10 m/s, 11 um above.
  CHECK(running_in_allowance(100 * kUm, gg, gg, 7) / kUm == Approx(22).epsilon(1e-12));
  CHECK(running_in_allowance(100 * kUm, gg, gg, 11) / kUm == Approx(11).epsilon(1e-12));
  // (79): 0.075 f, 3 um at most at any speed.
  CHECK(running_in_allowance(20 * kUm, eh, eh, 1) / kUm == Approx(1.5).epsilon(1e-12));
  CHECK(running_in_allowance(60 * kUm, eh, eh, 1) / kUm == Approx(3).epsilon(1e-12));
  // (80): the mean of pinion and wheel, (2.1333 + 1.5) / 2.
  CHECK(running_in_allowance(20 * kUm, st, eh, 3) / kUm == Approx(1.8166667).epsilon(1e-7));
  // Table 8 NOTE 1: (1500/97 - 18.45)^2 / 18 + 1.5 = 1.9953716 um; NOTE 2: the mean.
  CHECK(running_in_tip_relief(eh, eh) / kUm == Approx(1.9953716).epsilon(1e-7));
  // 500 N/mm^2: (5.1546 - 18.45)^2/18 + 1.5 = 11.3204 um; mean with 1.9954 um = 6.6579 um.
  CHECK(running_in_tip_relief(gg, eh) / kUm == Approx(6.657870).epsilon(1e-6));

  auto in = hand_case();
  in.running_in_pitch.reset();
  in.running_in_profile.reset();
  in.tip_relief.reset();
  in.materials = {{eh, eh}};
  const auto r = at_ratio(in, 0.5);
  CHECK(r.running_in_pitch / kUm == Approx(0.75).epsilon(1e-12));
  CHECK(r.running_in_profile / kUm == Approx(0.6).epsilon(1e-12));
  CHECK(r.tip_relief / kUm == Approx(1.9953716).epsilon(1e-7));
}

TEST_CASE("reduced masses", "[geometry][iso6336][kv]") {
  // (7), (8): J1* = 0.5 kg m at r_b1 = 0.5 m and J2* = 2 kg m at r_b2 = 1 m: m* = 2 and 2 -> 1.
  CHECK(reduced_mass_from_inertias(0.5, 0.5, 2, 1) == Approx(1.0).epsilon(1e-15));
  // Solid disc: m* = pi/8 d_m^4/d_b^2 rho; d_m = 0.2, d_b = 0.18, rho = 7850: 38.7524 kg/m
  // (= J*/r_b^2 with J* = rho pi d_m^4/32); a bore q = 0.5 removes 1/16 of it.
  const double m = equivalent_mass(0.2, 0.18, 0, 7850);
  CHECK(m == Approx(kPi / 8 * 0.0016 / 0.0324 * 7850).epsilon(1e-14));
  CHECK(m == Approx(7850 * kPi * 0.0016 / 32 / (0.09 * 0.09)).epsilon(1e-14));
  CHECK(equivalent_mass(0.2, 0.18, 0.5, 7850) == Approx(m * 15 / 16).epsilon(1e-14));
  // (30) = (7) with m2* = u^2 m1*.
  CHECK(reduced_mass_external_pair(0.2, 0.18, 0, 7850, 0, 7850, 3) ==
        Approx(m * 9 / 10).epsilon(1e-14));
  // (23), (24): m*_sun = 2, m*_pla = 1, p = 3: m_red,1 = 2/(3 + 2) = 0.4, m_red,2 = 1.
  const auto p = planetary_reduced_masses(2, 1, 3);
  CHECK(p.sun_planet == Approx(0.4).epsilon(1e-15));
  CHECK(p.planet_ring == 1.0);
}

TEST_CASE("impossible dynamic factor input is rejected", "[geometry][iso6336][kv][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto bad = [](auto change) {
    auto in = hand_case();
    in.pinion_speed = 1000;
    change(in);
    return in;
  };
  REQUIRE_NOTHROW(dynamic_factor(bad([](DynamicFactorInput&) {})));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.reduced_mass = 0; })),
                      Contains("reduced mass m_red [kg/m] must be finite and positive (got 0)"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([&](auto& in) { in.reduced_mass = nan; })),
                      Contains("reduced mass"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.reduced_mass = -3; })),
                      Contains("reduced mass"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([&](auto& in) { in.single_stiffness = nan; })),
                      Contains("single stiffness"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.mesh_stiffness = INFINITY; })),
                      Contains("mesh stiffness"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.pinion_speed = -1; })),
                      Contains("pinion speed"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.tangential_force = 0; })),
                      Contains("tangential force"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.face_width = 0; })),
                      Contains("face width"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.total_contact_ratio = 1; })),
                      Contains("epsilon_gamma must exceed 1"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.z2 = 10; })),
                      Contains("must be at least z1"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.base_pitch_deviation = -1e-6; })),
                      Contains("base pitch deviation"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.running_in_pitch = 11e-6; })),
                      Contains("y_p = 11 um exceeds f_pb = 10 um"));
  REQUIRE_THROWS_WITH(dynamic_factor(bad([](auto& in) { in.tip_relief.reset(); })),
                      Contains("materials are needed for the running-in tip relief C_ay"));
  REQUIRE_THROWS_WITH(
      dynamic_factor(bad([](auto& in) {
        in.materials = {{GearMaterial{RunningInMaterial::Steel, 0}, GearMaterial{}}};
        in.running_in_pitch.reset();
      })),
      Contains("sigma_Hlim of the pinion must be finite and positive"));
  REQUIRE_THROWS_WITH(planetary_reduced_masses(1, 1, 0), Contains("number of planets"));
  REQUIRE_THROWS_WITH(equivalent_mass(0.2, 0.18, 1, 7850), Contains("bore ratio"));
}
