#pragma once
// Test support: a reproducible vector of uniform entries in [-1, 1] (right-hand sides).
#include <random>

#include "core/types.hpp"

namespace hygear::test {

inline Vec random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace hygear::test
