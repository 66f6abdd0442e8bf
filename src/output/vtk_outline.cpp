#include "output/vtk_outline.hpp"

#include <algorithm>
#include <cmath>

#include "output/vtk_series.hpp"

namespace hygear::output {

namespace {
constexpr int kDiscPoints = 48;
// Trapezoid tooth, as fractions of the angular pitch either side of the tooth centre line.
constexpr double kRootHalfWidth = 0.30;
constexpr double kTipHalfWidth = 0.15;
constexpr double kSlitHalfWidth = 1e-3;  // internal gears' keyhole slit, fraction of the pitch
}  // namespace

std::vector<Eigen::Vector2d> body_outline(const BodyShape& s) {
  std::vector<Eigen::Vector2d> pts;
  auto polar = [](double r, double a) { return Eigen::Vector2d(r * std::cos(a), r * std::sin(a)); };
  if (s.teeth <= 0 || s.inner_radius <= 0) {
    pts.reserve(kDiscPoints);
    for (int j = 0; j < kDiscPoints; ++j)
      pts.push_back(polar(s.outer_radius, 2 * kPi * j / kDiscPoints));
    return pts;
  }
  const double r_small = std::min(s.outer_radius, s.inner_radius);
  const double r_large = std::max(s.outer_radius, s.inner_radius);
  const double r_tip = s.internal ? r_small : r_large;
  const double r_root = s.internal ? r_large : r_small;
  const double pitch = 2 * kPi / s.teeth;
  std::vector<Eigen::Vector2d> teeth;
  teeth.reserve(4 * static_cast<std::size_t>(s.teeth));
  for (int k = 0; k < s.teeth; ++k) {
    const double c = k * pitch;
    teeth.push_back(polar(r_root, c - kRootHalfWidth * pitch));
    teeth.push_back(polar(r_tip, c - kTipHalfWidth * pitch));
    teeth.push_back(polar(r_tip, c + kTipHalfWidth * pitch));
    teeth.push_back(polar(r_root, c + kRootHalfWidth * pitch));
  }
  if (!s.internal) return teeth;

  // Rim: 1.5 tooth heights (at least 2 % of the root radius) outside the root circle, so that
  // its chords stay clear of the root points.
  const double r_rim = r_root + std::max(1.5 * (r_root - r_tip), 0.02 * r_root);
  const int n_rim = std::max(kDiscPoints, s.teeth);
  // The keyhole's slit runs radially through the middle of the root land between the last
  // tooth and tooth 0 (angle beta). It is a hair wide (2 delta) rather than of zero width:
  // vtkPolygon's ear cut (ParaView's Triangulate filter and display option; its plain renderer
  // fills a polygon as a fan, wrong for any concave one) fails on coincident points.
  const double beta = -0.5 * pitch;
  const double delta = kSlitHalfWidth * pitch;
  const double chord = r_root * std::cos((0.5 - kRootHalfWidth) * pitch);  // land's distance
  auto on_land = [&](double a) { return polar(chord / std::cos(a - beta), a); };
  pts.reserve(static_cast<std::size_t>(n_rim) + 1 + teeth.size() + 2);
  for (int j = 0; j <= n_rim; ++j)
    pts.push_back(polar(r_rim, beta + delta + (2 * kPi - 2 * delta) * j / n_rim));
  pts.push_back(on_land(beta - delta));
  for (std::size_t i = teeth.size(); i-- > 0;) pts.push_back(teeth[i]);  // clockwise: the hole
  pts.push_back(on_land(beta + delta));  // the closing edge runs back out to the rim
  return pts;
}

std::vector<std::vector<long long>> extrusion_cells(long long n, long long first) {
  std::vector<std::vector<long long>> cells(3);
  for (long long i = 0; i <= n; ++i) {
    if (i < n) {
      cells[0].push_back(first + n - 1 - i);  // bottom, reversed: its normal points to -z
      cells[1].push_back(first + n + i);
    }
    cells[2].push_back(first + n + i % n);  // (t_i, b_i, t_i+1) is outward like (b_i, b_i+1, t_i+1)
    cells[2].push_back(first + i % n);
  }
  return cells;
}

}  // namespace hygear::output
