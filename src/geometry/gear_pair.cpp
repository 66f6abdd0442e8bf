#include "geometry/gear_pair.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/types.hpp"

namespace hygear::geometry {

namespace {

/// The streamed parts as one message (4 significant digits).
template <class... Parts>
std::string message(const Parts&... parts) {
  std::ostringstream os;
  os << std::setprecision(4);
  (os << ... << parts);
  return os.str();
}

/// Throws GearPairError blaming field, with the message built from the streamed parts.
template <class... Parts>
[[noreturn]] void fail(GearPairField field, const Parts&... parts) {
  throw GearPairError(field, message(parts...));
}

using F = GearPairField;

void validate(const GearPairInput& in) {
  if (in.z1 < 3) fail(F::Teeth, "gear 1 has ", in.z1, " teeth; at least 3 are needed");
  if (in.z2 < 3) fail(F::Teeth, "gear 2 has ", in.z2, " teeth; at least 3 are needed");
  if (in.internal && in.z2 <= in.z1)
    fail(F::Teeth, "the internal gear must have more teeth than the pinion (z1 = ", in.z1,
         ", z2 = ", in.z2, ")");
  // Negated comparisons so that NaN is rejected too.
  if (!(in.normal_module > 0))
    fail(F::NormalModule, "normal module must be positive (got ", in.normal_module, " m)");
  if (!(in.face_width > 0))
    fail(F::FaceWidth, "face width must be positive (got ", in.face_width, " m)");
  if (!(in.pressure_angle > 0 && in.pressure_angle < 45 * kDeg))
    fail(F::PressureAngle, "pressure angle ", in.pressure_angle / kDeg,
         " deg is outside (0, 45) deg");
  if (!(std::abs(in.helix_angle) < 60 * kDeg))
    fail(F::HelixAngle, "helix angle ", in.helix_angle / kDeg,
         " deg is too large: |beta| must be below 60 deg");
  if (!(in.center_distance >= 0))
    fail(F::CenterDistance, "centre distance must be positive (or 0 = from profile shifts), got ",
         in.center_distance, " m");
  if (!std::isfinite(in.x1) || !std::isfinite(in.x2))
    fail(std::isfinite(in.x1) ? F::ProfileShift2 : F::ProfileShift1,
         "profile shifts must be finite (x1 = ", in.x1, ", x2 = ", in.x2, ")");
  if (!(in.dedendum_coefficient > 0))
    fail(F::DedendumCoefficient, "dedendum coefficient h_fP/m_n must be positive (got ",
         in.dedendum_coefficient, ")");
}

/// Every derived length and the contact ratios must be finite and positive; an overflow (e.g.
/// from a module of 1e300 m) is blamed on the input the quantity grows with.
void require_finite_geometry(const GearPairGeometry& g) {
  for (double r : {g.reference_radius1, g.reference_radius2, g.base_radius1, g.base_radius2,
                   g.working_radius1, g.working_radius2, g.tip_radius1, g.tip_radius2})
    if (!(std::isfinite(r) && r > 0))
      fail(F::NormalModule, "a derived radius is ", r, " m: the normal module is too large");
  if (!std::isfinite(g.center_distance))
    fail(F::CenterDistance, "the derived centre distance is ", g.center_distance, " m");
  if (!std::isfinite(g.overlap_ratio))
    fail(F::FaceWidth, "the overlap ratio b sin(beta) / (pi m_n) = ", g.overlap_ratio,
         " is not finite: the face width is too large");
}

/// The ISO 6336-1 stiffness must be finite and positive: c' depends on z and x, k = c' b on b.
void require_finite_stiffness(const GearPairGeometry& g) {
  if (!(std::isfinite(g.mesh_stiffness_per_width) && g.mesh_stiffness_per_width > 0))
    fail(F::ProfileShifts, "ISO 6336-1 stiffness per face width ", g.mesh_stiffness_per_width,
         " N/m^2 is not finite and positive");
  if (!(std::isfinite(g.mesh_stiffness) && g.mesh_stiffness > 0))
    fail(F::FaceWidth, "ISO 6336-1 mesh stiffness c_gamma_alpha b = ", g.mesh_stiffness,
         " N/m is not a finite positive number: the face width is too large");
}

/// Pointed teeth are impossible to make and to load: the tip thickness must be positive.
void require_tip_thickness(const GearPairInput& in, const GearPairGeometry& g) {
  const double s1 =
      tip_tooth_thickness(in.z1, in.x1, in.pressure_angle, g.transverse_pressure_angle,
                          g.base_radius1, g.tip_radius1, false);
  const double s2 =
      tip_tooth_thickness(in.z2, in.x2, in.pressure_angle, g.transverse_pressure_angle,
                          g.base_radius2, g.tip_radius2, in.internal);
  if (!(s1 > 0))
    fail(F::ProfileShift1, "gear 1 has pointed teeth: tip tooth thickness ", s1 * 1e3,
         " mm <= 0 (profile shift x1 = ", in.x1, " is too large)");
  if (!(s2 > 0))
    fail(F::ProfileShift2, "gear 2 has pointed teeth: tip tooth thickness ", s2 * 1e3,
         " mm <= 0 (profile shift x2 = ", in.x2, " is too ", in.internal ? "negative" : "large",
         ")");
}

/// inv(a) near 0 from the Taylor series of tan(a) - a (tan a - a loses digits there).
double involute_series(double a) {
  const double a2 = a * a;
  // Coefficients of a^3, a^5, ..., a^13 in tan(a) - a.
  const double c[] = {1.0 / 3,     2.0 / 15,        17.0 / 315,
                      62.0 / 2835, 1382.0 / 155925, 21844.0 / 6081075};
  double s = 0;
  for (int k = 5; k >= 0; --k) s = s * a2 + c[k];
  return s * a2 * a;
}

}  // namespace

double involute(double alpha) {
  if (std::abs(alpha) < 0.1) return involute_series(alpha);
  return std::tan(alpha) - alpha;
}

double inverse_involute(double inv) {
  if (!(inv >= 0) || std::isinf(inv))
    throw std::invalid_argument(
        message("inverse involute needs a finite value >= 0 (got ", inv, ")"));
  if (inv == 0) return 0;
  // Both starts lie at or right of the root (inv > a^3/3 and tan a = inv + a < inv + pi/2), and
  // inv(a) is increasing and convex on [0, pi/2), so Newton decreases monotonically to the root.
  double a = std::min(std::cbrt(3 * inv), std::atan(inv + kPi / 2));
  for (int it = 0; it < 100; ++it) {
    const double t = std::tan(a);
    const double step = (involute(a) - inv) / (t * t);  // d inv/d a = tan^2 a
    if (!(step > 0)) break;                             // root reached to rounding
    a -= step;
    if (step <= 1e-14 * a) break;
  }
  return a;
}

GearPairGeometry gear_pair_geometry(const GearPairInput& in) {
  validate(in);
  GearPairGeometry g;
  const double mn = in.normal_module, an = in.pressure_angle, beta = in.helix_angle;
  const double z1 = in.z1, z2 = in.z2, b = in.face_width;
  const double s = in.internal ? -1.0 : 1.0;  // z2 +- z1, r2 +- r1

  // ISO 21771 transverse quantities.
  const double mt = mn / std::cos(beta);
  const double at = std::atan(std::tan(an) / std::cos(beta));
  const double beta_b = std::asin(std::sin(beta) * std::cos(an));
  g.transverse_module = mt;
  g.z1 = in.z1, g.z2 = in.z2, g.normal_module = mn, g.helix_angle = beta;
  g.transverse_pressure_angle = at;
  g.base_helix_angle = beta_b;
  g.reference_radius1 = mt * z1 / 2;
  g.reference_radius2 = mt * z2 / 2;
  g.base_radius1 = g.reference_radius1 * std::cos(at);
  g.base_radius2 = g.reference_radius2 * std::cos(at);
  const double a = mt * (z2 + s * z1) / 2;
  g.reference_center_distance = a;
  const double rb_sum = g.base_radius2 + s * g.base_radius1;  // = a cos(alpha_t)

  // Working pressure angle and centre distance.
  if (in.center_distance > 0) {
    const double aw = in.center_distance;
    if (!(aw > rb_sum))
      fail(F::CenterDistance, "centre distance ", aw, " m is smaller than the ",
           in.internal ? "difference" : "sum", " of base radii ", rb_sum,
           " m: the gears cannot mesh");
    g.center_distance = aw;
    g.working_pressure_angle = std::acos(rb_sum / aw);  // cos(alpha_wt) = a cos(alpha_t) / a_w
  } else {
    // inv(alpha_wt) = inv(alpha_t) + 2 tan(alpha_n) (x1 + x2)/(z1 + z2) with ISO-signed z2 < 0
    // for the ring: for an internal pair (x1 + x2)/(z1 - z2) with z2 > 0 here.
    const double shift_sum = in.x1 + in.x2;
    const double inv_wt = involute(at) + 2 * std::tan(an) * s * shift_sum / (z2 + s * z1);
    if (!(inv_wt > 0))
      fail(F::ProfileShifts, "profile shifts x1 = ", in.x1, ", x2 = ", in.x2, " are too ",
           in.internal ? "positive" : "negative", " for z1 = ", in.z1, ", z2 = ", in.z2,
           ": no working pressure angle exists");
    if (!std::isfinite(inv_wt))
      fail(F::ProfileShifts, "profile shifts x1 = ", in.x1, ", x2 = ", in.x2,
           " are too large: no working pressure angle exists");
    g.working_pressure_angle = inverse_involute(inv_wt);
    g.center_distance = rb_sum / std::cos(g.working_pressure_angle);
  }
  const double awt = g.working_pressure_angle, aw = g.center_distance;
  g.working_radius1 = g.base_radius1 / std::cos(awt);
  g.working_radius2 = g.base_radius2 / std::cos(awt);

  // Tip radii without tip shortening; the ring's tip is its inner circle (ISO 21771 sign of x2).
  g.tip_radius1 = g.reference_radius1 + mn * (1 + in.x1);
  g.tip_radius2 = g.reference_radius2 + s * mn * (1 + in.x2);
  require_finite_geometry(g);
  if (!(g.tip_radius1 > g.base_radius1))
    fail(F::ProfileShift1, "tip radius of gear 1 (", g.tip_radius1,
         " m) is not above its base radius (", g.base_radius1, " m): profile shift x1 = ", in.x1,
         " is too negative");
  if (!(g.tip_radius2 > g.base_radius2))
    fail(F::ProfileShift2, "tip radius of gear 2 (", g.tip_radius2,
         " m) is not above its base radius (", g.base_radius2, " m): profile shift x2 = ", in.x2,
         " is too ", in.internal ? "positive" : "negative");
  require_tip_thickness(in, g);

  // Contact ratios: path of contact / transverse base pitch (pi m_t cos alpha_t).
  const double g1 = std::sqrt(g.tip_radius1 * g.tip_radius1 - g.base_radius1 * g.base_radius1);
  const double g2 = std::sqrt(g.tip_radius2 * g.tip_radius2 - g.base_radius2 * g.base_radius2);
  const double path = g1 + s * g2 - s * aw * std::sin(awt);
  g.transverse_contact_ratio = path / (kPi * mt * std::cos(at));
  g.overlap_ratio = b * std::abs(std::sin(beta)) / (kPi * mn);
  g.total_contact_ratio = g.transverse_contact_ratio + g.overlap_ratio;
  if (!(g.transverse_contact_ratio >= 1))
    fail(F::Teeth, "contact ratio ", g.transverse_contact_ratio,
         " < 1: the gears cannot mesh continuously");

  // ISO 6336-1:2006 clause 9.3 (method B). Virtual teeth z_n = z / (cos^2 beta_b cos beta).
  // For an internal gear z_n2 = infinity (ring tooth treated as a rack tooth), so the C3 and C7
  // terms vanish; x2 enters with its ISO 21771 sign.
  // ISO 6336-1 numbers the pinion (the gear with fewer teeth) 1: q' is not symmetric in the two
  // gears, so an external pair entered wheel first is evaluated with its gears swapped.
  const bool wheel_first = !in.internal && z1 > z2;
  const double zn_den = std::cos(beta_b) * std::cos(beta_b) * std::cos(beta);
  const double zn1 = (wheel_first ? z2 : z1) / zn_den;
  const double inv_zn2 = in.internal ? 0.0 : zn_den / (wheel_first ? z1 : z2);
  const double x1 = wheel_first ? in.x2 : in.x1, x2 = wheel_first ? in.x1 : in.x2;
  const double q = 0.04723 + 0.15551 / zn1 + 0.25791 * inv_zn2 - 0.00635 * x1 - 0.11654 * x1 / zn1 -
                   0.00193 * x2 - 0.24188 * x2 * inv_zn2 + 0.00529 * x1 * x1 +
                   0.00182 * x2 * x2;  // q' [mm um / N]
  if (!(q > 0))
    fail(F::ProfileShifts, "ISO 6336-1 flexibility q' = ", q, " is not positive (x1 = ", x1,
         ", x2 = ", x2, ")");
  const double kNPerMmUm = 1e9;  // 1 N/(mm um) = 1e9 N/m^2
  const double c_th = kNPerMmUm / q;
  const double CM = 0.8, CR = 1.0;  // C_M theory-vs-measurement, C_R solid blank
  const double CB = (1 + 0.5 * (1.2 - in.dedendum_coefficient)) * (1 - 0.02 * (20.0 - an / kDeg));
  g.theoretical_single_stiffness = c_th;
  g.single_stiffness = c_th * CM * CR * CB * std::cos(beta);  // c'
  g.mesh_stiffness_per_width = g.single_stiffness * (0.75 * g.transverse_contact_ratio + 0.25);
  g.mesh_stiffness = g.mesh_stiffness_per_width * b;
  require_finite_stiffness(g);
  return g;
}

double tip_tooth_thickness(int z, double x, double normal_pressure_angle,
                           double transverse_pressure_angle, double base_radius, double tip_radius,
                           bool internal) {
  // Half-angle of the tooth on the reference circle, s_t / d = pi/(2z) + 2 x tan(alpha_n) / z;
  // along the involute the tooth narrows outwards by inv(alpha_y) - inv(alpha_t) (external) and
  // inwards for an internal gear, whose tip circle lies inside its reference circle.
  const double zd = z;
  const double half_angle = kPi / (2 * zd) + 2 * x * std::tan(normal_pressure_angle) / zd;
  const double alpha_tip = std::acos(std::min(1.0, base_radius / tip_radius));
  const double drift = involute(transverse_pressure_angle) - involute(alpha_tip);
  return 2 * tip_radius * (internal ? half_angle - drift : half_angle + drift);
}

}  // namespace hygear::geometry
