#pragma once
// The ISO gear standards' units in SI, and their argument checks' error: ISO 1328-1 and ISO 6336
// give their formulas in mm, um, N/mm and N/mm^2; HyGear keeps SI (m, N, Pa) everywhere else.
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace hygear::geometry::iso {

constexpr double kMm = 1e-3;     // 1 mm in m
constexpr double kUm = 1e-6;     // 1 um in m
constexpr double kMPa = 1e6;     // 1 N/mm^2 in Pa
constexpr double kNPerMm = 1e3;  // 1 N/mm in N/m

/// Throws std::invalid_argument with the parts streamed at the given precision.
template <class... Parts>
[[noreturn]] void fail(int precision, const Parts&... parts) {
  std::ostringstream os;
  os << std::setprecision(precision);
  (os << ... << parts);
  throw std::invalid_argument(os.str());
}

}  // namespace hygear::geometry::iso
