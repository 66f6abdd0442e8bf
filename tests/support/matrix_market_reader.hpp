#pragma once
// Test support: a minimal Matrix Market reader (coordinate or array, real general), written
// independently of HyGear's writer so that the export tests check the files, not the code.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/types.hpp"

namespace hygear::test {

inline Mat read_mtx(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string header, line;
  std::getline(in, header);
  while (std::getline(in, line) && line.rfind("%", 0) == 0) {
  }
  std::istringstream dims(line);
  int rows = 0, cols = 0, nnz = 0;
  dims >> rows >> cols;
  Mat A = Mat::Zero(rows, cols);
  if (header.find("coordinate") != std::string::npos) {
    dims >> nnz;
    for (int k = 0; k < nnz; ++k) {
      int i, j;
      double v;
      in >> i >> j >> v;
      A(i - 1, j - 1) += v;
    }
  } else {
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) in >> A(i, j);
  }
  return A;
}

}  // namespace hygear::test
