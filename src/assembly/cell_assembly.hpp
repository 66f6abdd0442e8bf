#pragma once
// Assembling the element matrices of a solid mesh's cells into global K and M (node i's DOFs
// d i + c, c < d): one loop for every solid element kind (plane_stress.hpp, solid_hex.hpp).
#include <stdexcept>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "model/solid_mesh.hpp"

namespace hygear {

struct SolidMatrices {
  SpMat K, M;  ///< d DOFs per node: node i's are d i + (0: x, 1: y, 2: z)
};

/// element(corners) -> {K, M} for a cell of the given type, corners one node per row with d
/// coordinates; other cell types are refused with std::invalid_argument naming the cell.
template <int D, int N, class Element>
SolidMatrices assemble_cells(const SolidMesh& mesh, const std::vector<int>& cells, CellType type,
                             const Element& element) {
  std::vector<Triplet> tk, tm;
  for (const int c : cells) {
    const MeshCell& cell = mesh.cells.at(static_cast<std::size_t>(c));
    if (cell.type != type)
      throw std::invalid_argument("element " + std::to_string(cell.tag) + " is a " +
                                  cell_name(cell.type) + "; this element kind needs " +
                                  cell_name(type) + "s");
    Eigen::Matrix<double, N, D> x;
    for (int i = 0; i < N; ++i)
      x.row(i) = mesh.nodes[static_cast<std::size_t>(cell.nodes[static_cast<std::size_t>(i)])]
                     .template head<D>()
                     .transpose();
    const auto e = element(x);
    for (int i = 0; i < D * N; ++i)
      for (int j = 0; j < D * N; ++j) {
        const int a = D * cell.nodes[static_cast<std::size_t>(i / D)] + i % D;
        const int b = D * cell.nodes[static_cast<std::size_t>(j / D)] + j % D;
        tk.emplace_back(a, b, e.K(i, j));
        tm.emplace_back(a, b, e.M(i, j));
      }
  }
  const int n = D * static_cast<int>(mesh.nodes.size());
  SolidMatrices s;
  s.K.resize(n, n), s.M.resize(n, n);
  s.K.setFromTriplets(tk.begin(), tk.end());
  s.M.setFromTriplets(tm.begin(), tm.end());
  return s;
}

}  // namespace hygear
