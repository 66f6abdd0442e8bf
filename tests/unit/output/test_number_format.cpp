// Requirement: CSV numbers read as printf("%.10g") writes them. Over a million values of every
// magnitude the hand-made formatter gives printf's text, except for near-ties where the tenth
// digit may differ by one (then the values agree to 1e-9 relative); special values and the
// switch between fixed and exponential forms are exact.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "output/csv_writer.hpp"

using hygear::output::format_number;

namespace {
std::string printf_g10(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
}  // namespace

TEST_CASE("numbers are written as printf %.10g", "[output][csv]") {
  for (const double v : std::initializer_list<double>{0.0,
                                                      -0.0,
                                                      1.0,
                                                      -1.0,
                                                      0.1,
                                                      1e-4,
                                                      1e-5,
                                                      9.9999999995e-5,
                                                      123456789.0,
                                                      1234567890.0,
                                                      12345678901.0,
                                                      9999999999.5,
                                                      0.30000000000000004,
                                                      1e22,
                                                      1e-22,
                                                      1e300,
                                                      -1e-300,
                                                      5e-324,
                                                      INFINITY,
                                                      -INFINITY,
                                                      2.5,
                                                      1e9,
                                                      1e10,
                                                      999999.9999})
    CHECK(format_number(v) == printf_g10(v));
  CHECK(format_number(NAN) == "nan");
}

TEST_CASE("a million random values match printf to the tenth digit", "[output][csv]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  int differ = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double v = (i % 2 ? -1 : 1) * mantissa(rng) * std::pow(10.0, exponent(rng));
    const std::string ours = format_number(v), theirs = printf_g10(v);
    if (ours == theirs) continue;
    ++differ;
    INFO(ours << " vs " << theirs);
    CHECK(std::abs(std::strtod(ours.c_str(), nullptr) - std::strtod(theirs.c_str(), nullptr)) <=
          1.0000001e-9 * std::abs(v));
  }
  CHECK(differ < 100);  // near-ties only
}
