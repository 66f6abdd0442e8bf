// How a distributed solve cuts its matrix (linsolve/petsc/row_partition.hpp): PETSc's
// partitioner finds the arcs of a ring whatever its numbering, whole nodes at a time, and the
// renumbered pattern holds the same entries.
#if HYGEAR_HAVE_PETSC
#include "linsolve/petsc/row_partition.hpp"

#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <vector>

using hygear::linsolve::petsc::partition_rows;
using hygear::linsolve::petsc::renumber_pattern;
using hygear::linsolve::petsc::RowPartition;

namespace {

// A ring of `nodes` nodes with `bs` unknowns each, the nodes numbered in a scrambled order
// (ring position p is node (p * step) % nodes), every unknown of a node coupled to every unknown
// of its two neighbours and itself: CSR with sorted columns.
struct RingPattern {
  std::vector<PetscInt> row_ptr{0}, col;
  std::vector<int> position;  ///< ring position of each node
};

RingPattern scrambled_ring(int nodes, int bs, int step) {
  RingPattern g;
  std::vector<int> node_at(nodes);
  g.position.assign(nodes, 0);
  for (int p = 0; p < nodes; ++p) node_at[p] = (p * step) % nodes, g.position[node_at[p]] = p;
  for (int u = 0; u < nodes; ++u) {
    const int p = g.position[u];
    std::set<int> around = {u, node_at[(p + 1) % nodes], node_at[(p + nodes - 1) % nodes]};
    for (int c = 0; c < bs; ++c) {
      for (int v : around)
        for (int d = 0; d < bs; ++d) g.col.push_back(v * bs + d);
      g.row_ptr.push_back(static_cast<PetscInt>(g.col.size()));
    }
  }
  return g;
}

}  // namespace

TEST_CASE("row partition: PETSc's partitioner cuts a scrambled ring into two arcs, node by node",
          "[linsolve][petsc][mpi]") {
  const int nodes = 60, bs = 3;
  const RingPattern g = scrambled_ring(nodes, bs, 7);  // 7 and 60 are coprime
  const PetscInt n = nodes * bs;
  const RowPartition p = partition_rows(n, g.row_ptr, g.col, bs, 2, "test");
  REQUIRE(p.first_row.size() == 3);
  CHECK(p.first_row[0] == 0);
  CHECK(p.first_row[2] == n);
  CHECK(p.first_row[1] % bs == 0);
  CHECK(std::abs(p.first_row[1] - n / 2) <= 3 * bs);  // balanced to a few nodes
  // a permutation, whole nodes kept together and in order
  std::vector<PetscInt> sorted = p.old_of_new;
  std::sort(sorted.begin(), sorted.end());
  for (PetscInt i = 0; i < n; ++i) REQUIRE(sorted[i] == i);
  for (PetscInt r = 0; r < n; r += bs)
    for (int c = 1; c < bs; ++c) CHECK(p.old_of_new[r + c] == p.old_of_new[r] + c);
  // two arcs: along the ring the part changes twice (a block cut of the scrambled numbering
  // would change it at nearly every step)
  std::vector<int> part_at(nodes);
  for (int q = 0; q < 2; ++q)
    for (int r = p.first_row[q]; r < p.first_row[q + 1]; r += bs)
      part_at[g.position[p.old_of_new[r] / bs]] = q;
  int changes = 0;
  for (int i = 0; i < nodes; ++i) changes += part_at[i] != part_at[(i + 1) % nodes];
  CHECK(changes == 2);

  // the renumbered pattern: entry (i, j) new is (old_of_new[i], old_of_new[j]) old
  std::vector<PetscInt> new_ptr, new_col, slot_of;
  renumber_pattern(p, g.row_ptr, g.col, new_ptr, new_col, slot_of);
  REQUIRE(new_col.size() == g.col.size());
  std::map<std::pair<PetscInt, PetscInt>, PetscInt> old_slot;
  for (PetscInt i = 0; i < n; ++i)
    for (PetscInt k = g.row_ptr[i]; k < g.row_ptr[i + 1]; ++k) old_slot[{i, g.col[k]}] = k;
  for (PetscInt i = 0; i < n; ++i) {
    for (PetscInt k = new_ptr[i]; k < new_ptr[i + 1]; ++k) {
      CHECK(old_slot.at({p.old_of_new[i], p.old_of_new[new_col[k]]}) == slot_of[k]);
      if (k > new_ptr[i]) CHECK(new_col[k - 1] < new_col[k]);  // sorted within the row
    }
  }
}
#endif
