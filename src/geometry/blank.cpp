#include "geometry/blank.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/types.hpp"

namespace hygear::geometry {

MassProperties hollow_cylinder(double r_in, double r_out, double b, double rho) {
  std::ostringstream why;
  why << std::setprecision(4);
  // Negated comparisons so that NaN is rejected too.
  if (!(r_in >= 0))
    why << "inner radius must not be negative (got " << r_in << " m)";
  else if (!(r_out > r_in))
    why << "outer radius " << r_out << " m must exceed inner radius " << r_in << " m";
  else if (!(b > 0))
    why << "blank length must be positive (got " << b << " m)";
  else if (!(rho > 0))
    why << "density must be positive (got " << rho << " kg/m^3)";
  if (!why.str().empty()) throw std::invalid_argument(why.str());

  const double r2_sum = r_out * r_out + r_in * r_in;
  MassProperties p;
  p.mass = rho * kPi * (r_out * r_out - r_in * r_in) * b;
  p.polar_inertia = p.mass * r2_sum / 2;
  p.transverse_inertia = p.mass * (3 * r2_sum + b * b) / 12;
  return p;
}

}  // namespace hygear::geometry
