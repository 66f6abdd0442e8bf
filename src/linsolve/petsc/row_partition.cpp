#include "linsolve/petsc/row_partition.hpp"

#include <petscmat.h>

#include <algorithm>
#include <utility>

#include "linsolve/petsc/petsc_context.hpp"

namespace hygear::linsolve::petsc {

RowPartition partition_rows(PetscInt n, const std::vector<PetscInt>& row_ptr,
                            const std::vector<PetscInt>& col, int block_size, int parts,
                            const std::string& who) {
  initialize();
  const PetscInt bs = block_size > 1 && n % block_size == 0 ? block_size : 1;
  const PetscInt nodes = n / bs;
  // The node graph: u ~ v when a row of u has an entry in a column of v (u != v). MatCreateMPIAdj
  // takes the arrays (PetscMalloc'd) and frees them with the matrix.
  std::vector<PetscInt> seen(static_cast<std::size_t>(nodes), -1), neighbours;
  std::vector<PetscInt> start(static_cast<std::size_t>(nodes) + 1, 0);
  for (PetscInt u = 0; u < nodes; ++u) {
    const std::size_t before = neighbours.size();
    for (PetscInt r = u * bs; r < (u + 1) * bs; ++r)
      for (PetscInt k = row_ptr[r]; k < row_ptr[r + 1]; ++k) {
        const PetscInt v = col[k] / bs;
        if (v != u && seen[v] != u) seen[v] = u, neighbours.push_back(v);
      }
    std::sort(neighbours.begin() + static_cast<std::ptrdiff_t>(before), neighbours.end());
    start[u + 1] = static_cast<PetscInt>(neighbours.size());
  }
  PetscInt *ia = nullptr, *ja = nullptr;
  check(PetscMalloc1(nodes + 1, &ia), who, "PetscMalloc1");
  check(PetscMalloc1(std::max<std::size_t>(neighbours.size(), 1), &ja), who, "PetscMalloc1");
  std::copy(start.begin(), start.end(), ia);
  std::copy(neighbours.begin(), neighbours.end(), ja);
  ::Mat adjacency = nullptr;
  check(MatCreateMPIAdj(PETSC_COMM_SELF, nodes, nodes, ia, ja, nullptr, &adjacency), who,
        "MatCreateMPIAdj");
  MatPartitioning partitioner = nullptr;
  IS part_of = nullptr;
  PetscErrorCode code = MatPartitioningCreate(PETSC_COMM_SELF, &partitioner);
  if (!code) code = MatPartitioningSetAdjacency(partitioner, adjacency);
  if (!code) code = MatPartitioningSetNParts(partitioner, parts);
  if (!code) code = MatPartitioningSetType(partitioner, MATPARTITIONINGPTSCOTCH);
  if (!code) code = MatPartitioningSetFromOptions(partitioner);  // -mat_partitioning_type
  if (!code) code = MatPartitioningApply(partitioner, &part_of);
  RowPartition p;
  if (!code) {
    // Nodes part by part, each part's in their original order (a counting sort).
    const PetscInt* part = nullptr;
    ISGetIndices(part_of, &part);
    std::vector<int> count(static_cast<std::size_t>(parts) + 1, 0);
    for (PetscInt u = 0; u < nodes; ++u) ++count[static_cast<std::size_t>(part[u]) + 1];
    for (int q = 0; q < parts; ++q) count[q + 1] += count[q];
    p.first_row.resize(count.size());
    for (std::size_t q = 0; q < count.size(); ++q) p.first_row[q] = count[q] * static_cast<int>(bs);
    p.old_of_new.resize(static_cast<std::size_t>(n));
    for (PetscInt u = 0; u < nodes; ++u) {
      const PetscInt at = count[static_cast<std::size_t>(part[u])]++;
      for (PetscInt c = 0; c < bs; ++c) p.old_of_new[at * bs + c] = u * bs + c;
    }
    ISRestoreIndices(part_of, &part);
  }
  if (part_of) ISDestroy(&part_of);
  if (partitioner) MatPartitioningDestroy(&partitioner);
  MatDestroy(&adjacency);
  check(code, who, "MatPartitioningApply (cutting the matrix among the ranks)");
  return p;
}

void renumber_pattern(const RowPartition& p, const std::vector<PetscInt>& row_ptr,
                      const std::vector<PetscInt>& col, std::vector<PetscInt>& new_row_ptr,
                      std::vector<PetscInt>& new_col, std::vector<PetscInt>& slot_of) {
  const std::size_t n = p.old_of_new.size();
  std::vector<PetscInt> new_of_old(n);
  for (std::size_t r = 0; r < n; ++r) new_of_old[static_cast<std::size_t>(p.old_of_new[r])] = r;
  new_row_ptr.assign(n + 1, 0);
  new_col.clear();
  slot_of.clear();
  new_col.reserve(col.size());
  slot_of.reserve(col.size());
  std::vector<std::pair<PetscInt, PetscInt>> row;  // (new column, old slot)
  for (std::size_t r = 0; r < n; ++r) {
    const PetscInt o = p.old_of_new[r];
    row.clear();
    for (PetscInt k = row_ptr[o]; k < row_ptr[o + 1]; ++k) row.emplace_back(new_of_old[col[k]], k);
    std::sort(row.begin(), row.end());
    for (const auto& [c, k] : row) new_col.push_back(c), slot_of.push_back(k);
    new_row_ptr[r + 1] = static_cast<PetscInt>(new_col.size());
  }
}

}  // namespace hygear::linsolve::petsc
