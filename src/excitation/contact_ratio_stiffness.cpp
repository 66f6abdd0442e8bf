// Mesh stiffness from the contact ratios: the total contact-line length (Velex & Maatar 1996,
// J. Sound Vib. 191(5) 629-660) as a truncated Fourier series. The spur (transverse) rectangular
// wave of eps_alpha is averaged over a window of eps_beta mesh periods centred on theta, which
// multiplies harmonic j by sinc(pi j eps_beta). See mesh_stiffness.hpp and doc/theory.md §8.
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/types.hpp"
#include "excitation/mesh_stiffness.hpp"

namespace hygear::excitation {

namespace {

// sin(pi x), exactly 0 for whole x (argument reduced exactly to [-1/2, 1/2] around a whole
// number before multiplying by pi).
double sin_pi(double x) {
  const double r = std::remainder(x, 2.0);  // exact, in [-1, 1]
  if (r > 0.5) return std::sin(kPi * (1 - r));
  if (r < -0.5) return std::sin(kPi * (-1 - r));
  return std::sin(kPi * r);
}

// sinc(pi x) = sin(pi x) / (pi x), 1 at x = 0 and exactly 0 at whole x != 0.
double sinc_pi(double x) {
  return x == 0 ? 1.0 : sin_pi(x) / (kPi * x);
}

// Wraps the Fourier series with a description in terms of the contact ratios.
class ContactRatioStiffness final : public MeshStiffness {
 public:
  ContactRatioStiffness(std::unique_ptr<MeshStiffness> series, double eps_alpha, double eps_beta,
                        int harmonics)
      : series_(std::move(series)),
        eps_alpha_(eps_alpha),
        eps_beta_(eps_beta),
        harmonics_(harmonics) {}
  double value(double theta) const override { return series_->value(theta); }
  double mean() const override { return series_->mean(); }
  std::string describe() const override {
    const double n = std::floor(eps_alpha_), f = eps_alpha_ - n;
    char buf[160];
    if (eps_beta_ > 0)
      std::snprintf(buf, sizeof buf,
                    "contact lines: eps_alpha %.2f, eps_beta %.2f, Fourier order %d", eps_alpha_,
                    eps_beta_, harmonics_);
    else if (f > 0)
      std::snprintf(buf, sizeof buf,
                    "contact ratio %.2f: %.0f pairs for %.0f %% of the period, Fourier order %d",
                    eps_alpha_, n + 1, 100 * f, harmonics_);
    else
      std::snprintf(buf, sizeof buf, "contact ratio %.2f: %.0f pairs throughout, Fourier order %d",
                    eps_alpha_, n, harmonics_);
    return buf;
  }

 private:
  std::unique_ptr<MeshStiffness> series_;
  double eps_alpha_, eps_beta_;
  int harmonics_;
};

}  // namespace

FourierCoefficients contact_ratio_coefficients(double mean_stiffness,
                                               double transverse_contact_ratio,
                                               double overlap_ratio, int harmonics) {
  std::ostringstream why;
  why << std::setprecision(6);
  if (!(mean_stiffness > 0) || !std::isfinite(mean_stiffness))
    why << "mean mesh stiffness must be positive and finite (got " << mean_stiffness << " N/m)";
  else if (!(transverse_contact_ratio >= 1) || !std::isfinite(transverse_contact_ratio))
    why << "transverse contact ratio eps_alpha must be at least 1 and finite (got "
        << transverse_contact_ratio << ")";
  else if (!(overlap_ratio >= 0) || !std::isfinite(overlap_ratio))
    why << "overlap ratio eps_beta must be non-negative and finite (got " << overlap_ratio << ")";
  else if (harmonics < 0 || harmonics > kMaxStiffnessHarmonics)
    why << "number of harmonics must lie in [0, " << kMaxStiffnessHarmonics << "] (got "
        << harmonics << ")";
  if (!why.str().empty()) throw std::invalid_argument(why.str());

  // Spur wave k_pair (n + 1[0 <= theta < 2 pi f]): a_j = (k_pair / pi) int_0^{2 pi f} cos j theta,
  // b_j = (k_pair / pi) int_0^{2 pi f} sin j theta. Helical: times the centred-window factor
  // sinc(pi j eps_beta) (exactly 1 for eps_beta = 0, exactly 0 for whole eps_beta > 0).
  const double f = transverse_contact_ratio - std::floor(transverse_contact_ratio);
  const double k_pair = mean_stiffness / transverse_contact_ratio;
  FourierCoefficients c;
  c.mean = mean_stiffness;
  for (int j = 1; j <= harmonics; ++j) {
    const double s = std::sin(j * kPi * f);
    const double window = sinc_pi(j * overlap_ratio);
    c.cos_terms.push_back(window * (k_pair * std::sin(2 * kPi * j * f) / (j * kPi)));
    c.sin_terms.push_back(window * (k_pair * 2 * s * s / (j * kPi)));
  }
  return c;
}

std::unique_ptr<MeshStiffness> contact_ratio_stiffness(double mean_stiffness,
                                                       double transverse_contact_ratio,
                                                       double overlap_ratio, int harmonics) {
  FourierCoefficients c = contact_ratio_coefficients(mean_stiffness, transverse_contact_ratio,
                                                     overlap_ratio, harmonics);
  auto series = fourier_stiffness(c.mean, std::move(c.cos_terms), std::move(c.sin_terms));
  return std::make_unique<ContactRatioStiffness>(std::move(series), transverse_contact_ratio,
                                                 overlap_ratio, harmonics);
}

}  // namespace hygear::excitation
