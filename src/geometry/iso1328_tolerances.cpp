#include "geometry/iso1328_tolerances.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/types.hpp"
#include "geometry/iso_units.hpp"

namespace hygear::geometry {

namespace {

using iso::kMm;
using iso::kUm;

/// Scope of ISO 1328-1:2013 clause 1, in mm; negated comparisons reject NaN.
void require_in_scope(double value_mm, double low, double high, const char* name) {
  if (!(value_mm >= low && value_mm <= high))
    iso::fail(6, name, " = ", value_mm, " mm is outside ISO 1328-1:2013 (", low, " to ", high,
              " mm); its formulae are not to be extrapolated");
}

void validate(int tolerance_class, double d, double mn, double b) {
  if (tolerance_class < 1 || tolerance_class > 11)
    iso::fail(6, "flank tolerance class must be 1 to 11 (got ", tolerance_class, ")");
  require_in_scope(d / kMm, 5, 15000, "reference diameter d");
  require_in_scope(mn / kMm, 0.5, 70, "normal module m_n");
  require_in_scope(b / kMm, 4, 1200, "face width b");
}

}  // namespace

FlankTolerances iso1328_tolerances_unrounded(int tolerance_class, double reference_diameter,
                                             double normal_module, double face_width) {
  validate(tolerance_class, reference_diameter, normal_module, face_width);
  const double d = reference_diameter / kMm, m = normal_module / kMm, b = face_width / kMm;
  const double s = std::pow(std::sqrt(2.0), tolerance_class - 5) * kUm;  // 5.2.2, um -> m
  FlankTolerances t;
  t.single_pitch = (0.001 * d + 0.4 * m + 5) * s;                             // (5)
  t.cumulative_pitch = (0.002 * d + 0.55 * std::sqrt(d) + 0.7 * m + 12) * s;  // (6)
  t.profile_slope = (0.4 * m + 0.001 * d + 4) * s;                            // (7)
  t.profile_form = (0.55 * m + 5) * s;                                        // (8)
  t.profile_total = std::hypot(t.profile_slope, t.profile_form);              // (9)
  t.helix_slope = (0.05 * std::sqrt(d) + 0.35 * std::sqrt(b) + 4) * s;        // (10)
  t.helix_form = (0.07 * std::sqrt(d) + 0.45 * std::sqrt(b) + 4) * s;         // (11)
  t.helix_total = std::hypot(t.helix_slope, t.helix_form);                    // (12)
  return t;
}

double iso1328_round(double tolerance) {
  const double um = tolerance / kUm;
  // A relative nudge of 1e-9 keeps values printed as exact halves (e.g. 7.25 um) from falling
  // below the half by the rounding of the formulae.
  const double step = um > 10 ? 1.0 : um >= 5 ? 0.5 : 0.1;
  const double q = um / step;
  return std::round(q + std::copysign(1e-9 * std::abs(q), q)) * step * kUm;
}

FlankTolerances iso1328_tolerances(int tolerance_class, double reference_diameter,
                                   double normal_module, double face_width) {
  FlankTolerances t =
      iso1328_tolerances_unrounded(tolerance_class, reference_diameter, normal_module, face_width);
  for (double* v : {&t.single_pitch, &t.cumulative_pitch, &t.profile_total, &t.profile_form,
                    &t.profile_slope, &t.helix_total, &t.helix_form, &t.helix_slope})
    *v = iso1328_round(*v);
  return t;
}

double base_pitch_deviation(double single_pitch, double transverse_pressure_angle) {
  if (!(single_pitch >= 0 && std::isfinite(single_pitch)))
    iso::fail(6, "single pitch tolerance must be finite and not negative (got ", single_pitch,
              " m)");
  if (!(transverse_pressure_angle > 0 && transverse_pressure_angle < 1.5707963267948966))
    iso::fail(6, "transverse pressure angle must lie in (0, pi/2) (got ", transverse_pressure_angle,
              " rad)");
  return single_pitch * std::cos(transverse_pressure_angle);
}

MeshErrorAmplitudes mesh_error_amplitudes(const GearTolerancing& gear1,
                                          const GearTolerancing& gear2, double normal_module,
                                          double face_width, double transverse_pressure_angle) {
  const FlankTolerances t1 = iso1328_tolerances(gear1.tolerance_class, gear1.reference_diameter,
                                                normal_module, face_width);
  const FlankTolerances t2 = iso1328_tolerances(gear2.tolerance_class, gear2.reference_diameter,
                                                normal_module, face_width);
  MeshErrorAmplitudes e;
  e.transmission_error = 0.5 * std::hypot(t1.profile_form, t2.profile_form);
  e.runout1 = 0.5 * t1.cumulative_pitch;
  e.runout2 = 0.5 * t2.cumulative_pitch;
  e.single_pitch1 = t1.single_pitch;
  e.single_pitch2 = t2.single_pitch;
  e.base_pitch =
      base_pitch_deviation(std::max(t1.single_pitch, t2.single_pitch), transverse_pressure_angle);
  e.profile_form = std::max(t1.profile_form, t2.profile_form);
  return e;
}

}  // namespace hygear::geometry
