#pragma once
// Time-varying mesh stiffness k(theta) over one mesh period, theta the mesh phase angle
// (2 pi per tooth passage; theta = omega_m t + phase). The seed paper uses a 7-term Fourier
// series: k = k_m + sum_{j=1..3} (a_j cos j theta + b_j sin j theta).
//
// Units: stiffness in N/m, angles in rad. Every factory validates its input and throws
// std::invalid_argument naming the offending values; a stiffness that would become zero or
// negative anywhere over the period is rejected.
#include <memory>
#include <string>
#include <vector>

namespace hygear::excitation {

/// The most harmonics a stiffness series may have (a bound against a mistyped count).
constexpr int kMaxStiffnessHarmonics = 10000;

class MeshStiffness {
 public:
  virtual ~MeshStiffness() = default;
  /// k(theta) [N/m]; periodic with period 2 pi.
  virtual double value(double theta) const = 0;
  /// Mean over one period [N/m].
  virtual double mean() const = 0;
  virtual std::string describe() const = 0;
};

/// k = mean + sum_j (cos_j cos(j theta) + sin_j sin(j theta)) [N/m]; cos_terms[j - 1] and
/// sin_terms[j - 1] belong to harmonic j. The two lists may differ in length (missing terms are
/// zero). Throws std::invalid_argument if mean <= 0, a coefficient is not finite, or k <= 0
/// anywhere over the period (checked on a grid of at least 32 points per period of the highest
/// harmonic, each local minimum refined by golden-section search). At most 10000 harmonics.
std::unique_ptr<MeshStiffness> fourier_stiffness(double mean, std::vector<double> cos_terms,
                                                 std::vector<double> sin_terms);

/// Periodic table of (theta in [0, 2 pi), k) pairs, linear interpolation; theta strictly
/// increasing; throws std::invalid_argument otherwise.
/// Needs at least 2 points and k > 0 at every point. Between the last point and 2 pi + theta[0]
/// the table wraps around (linear from k.back() to k.front()). mean() is the exact integral of
/// this piecewise-linear periodic function divided by 2 pi.
std::unique_ptr<MeshStiffness> tabulated_stiffness(std::vector<double> theta,
                                                   std::vector<double> k);

/// From the contact ratios, as the total length of the contact lines (Velex & Maatar 1996,
/// J. Sound Vib. 191(5) 629-660; eps_alpha and eps_beta as in ISO 21771:2007).
///
/// Spur (transverse) part: eps_alpha = n + f (n whole, 0 <= f < 1) tooth pairs share the load;
/// over one period, n + 1 pairs are in contact for a fraction f of the period and n pairs for
/// 1 - f, each pair of stiffness k_pair = mean_stiffness / eps_alpha:
///   k_spur(theta) = k_pair (n + [0 <= theta < 2 pi f])            (theta mod 2 pi)
///     = k_pair [eps_alpha + sum_j (2 / (j pi)) sin(j pi f) cos(j (theta - pi f))]
///     = mean + sum_j (a_j cos j theta + b_j sin j theta),
///   a_j = k_pair sin(2 pi j f) / (j pi),  b_j = k_pair (1 - cos(2 pi j f)) / (j pi).
///
/// Helical: the contact line of each tooth pair is inclined by beta_b in the plane of action, so
/// the transverse sections across the face are shifted in mesh phase; from one face end to the
/// other the shift is eps_beta periods. With the stiffness per unit contact-line length constant,
/// k is k_spur averaged over the sections, i.e. k_spur convolved with a uniform window of width
/// eps_beta periods. The window is CENTRED: theta is the phase of the mid-face section,
///   k(theta) = (1 / eps_beta) int_{-eps_beta/2}^{eps_beta/2} k_spur(theta - 2 pi s) ds,
/// so each harmonic is multiplied by the real factor sinc(pi j eps_beta) = sin(pi j eps_beta) /
/// (pi j eps_beta) and keeps its phase:
///   a_j -> a_j sinc(pi j eps_beta),   b_j -> b_j sinc(pi j eps_beta).
/// The mean stays mean_stiffness; eps_beta = 0 is the spur series exactly (factor 1); a whole
/// eps_beta gives a constant stiffness (every factor 0). Theta = 0 is the start of the
/// (n + 1)-pair zone of the mid-face transverse section. The series is truncated at `harmonics`
/// (the seed paper: 3), which also avoids the jumps of the spur wave.
///
/// Requires mean_stiffness > 0 and finite, transverse_contact_ratio >= 1 and finite (below 1 the
/// mesh loses contact), overlap_ratio >= 0 and finite, and 0 <= harmonics <= 10000; throws
/// std::invalid_argument naming the offending value otherwise.
/// describe(): spur (eps_beta = 0) e.g. "contact ratio 1.62: 2 pairs for 62 % of the period,
/// Fourier order 3"; helical e.g. "contact lines: eps_alpha 1.62, eps_beta 0.94, Fourier order 3".
std::unique_ptr<MeshStiffness> contact_ratio_stiffness(double mean_stiffness,
                                                       double transverse_contact_ratio,
                                                       double overlap_ratio, int harmonics);

/// Coefficients of a truncated Fourier series of the mesh stiffness [N/m].
struct FourierCoefficients {
  double mean = 0;
  std::vector<double> cos_terms;  ///< a_j, index j - 1
  std::vector<double> sin_terms;  ///< b_j, index j - 1
  /// Number of series terms: the mean plus every cos and sin term (3 harmonics -> 7).
  int term_count() const { return 1 + static_cast<int>(cos_terms.size() + sin_terms.size()); }
};

/// The coefficients used by contact_ratio_stiffness (same validation).
FourierCoefficients contact_ratio_coefficients(double mean_stiffness,
                                               double transverse_contact_ratio,
                                               double overlap_ratio, int harmonics);

}  // namespace hygear::excitation
