#pragma once
// How a distributed solve cuts its matrix among the ranks: PETSc's graph partitioner
// (MatPartitioning; PT-Scotch in Debian's PETSc, chosen by `-mat_partitioning_type`) on the
// graph of the matrix's nodes (block_size unknowns each), then a renumbering that makes each
// part a block of consecutive rows, as an MPIAIJ matrix needs. For an FE ring the parts are arcs
// of the ring with few nodes on their boundaries, whatever the mesh generator's numbering.
#include <petscsys.h>

#include <string>
#include <vector>

namespace hygear::linsolve::petsc {

struct RowPartition {
  std::vector<PetscInt> old_of_new;  ///< row of the original matrix at each new row (size n)
  std::vector<int> first_row;        ///< part p holds new rows [first_row[p], first_row[p + 1])
};

/// Partitions the rows of an n x n CSR pattern (row_ptr, col) into `parts` parts, node by node
/// (block_size unknowns per node; 1 when n is not a multiple). who names the solver in errors
/// (NumericalError when the partitioner fails).
RowPartition partition_rows(PetscInt n, const std::vector<PetscInt>& row_ptr,
                            const std::vector<PetscInt>& col, int block_size, int parts,
                            const std::string& who);

/// The pattern with rows and columns renumbered (new_row_ptr, new_col: sorted within rows), and
/// for each new slot the original slot whose value goes there.
void renumber_pattern(const RowPartition& p, const std::vector<PetscInt>& row_ptr,
                      const std::vector<PetscInt>& col, std::vector<PetscInt>& new_row_ptr,
                      std::vector<PetscInt>& new_col, std::vector<PetscInt>& slot_of);

}  // namespace hygear::linsolve::petsc
