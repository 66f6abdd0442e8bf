#include "linsolve/petsc/petsc_solver.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <string>
#include <vector>

#include "linsolve/petsc/ksp_engine.hpp"
#include "linsolve/petsc/petsc_context.hpp"
#include "linsolve/petsc/solve_service.hpp"

namespace hygear::linsolve {

struct PetscSolver::Impl {
  // CSR copy of the CSC input: row_ptr/col of A's pattern, csr_of[k] = the CSR slot of A's
  // k-th stored value, so a refactorisation only scatters values.
  std::vector<PetscInt> row_ptr, col;
  std::vector<PetscScalar> val;
  std::vector<PetscInt> csr_of;
  std::vector<PetscScalar> near_null;  ///< n x k, orthonormal columns, column-major
  int null_count = 0, block_size = 1;
  std::string prefix;
  // One of them: this process's own solver, or (rank 0 of `mpirun -np K`, K > 1) the handle
  // on a solver spread over all ranks (linsolve/petsc/solve_service.hpp).
  std::unique_ptr<petsc::KspEngine> local;
  std::unique_ptr<petsc::SharedSolver> shared;
};

PetscSolver::PetscSolver(std::string options_prefix) : impl_(std::make_unique<Impl>()) {
  petsc::initialize();
  impl_->prefix = std::move(options_prefix);
}
PetscSolver::~PetscSolver() = default;

void PetscSolver::set_near_null_space(const Mat& modes, int block_size) {
  // MatNullSpaceCreate wants orthonormal vectors: the thin Q of a QR factorisation.
  const Eigen::HouseholderQR<Mat> qr(modes);
  const Mat q = qr.householderQ() * Mat::Identity(modes.rows(), modes.cols());
  impl_->near_null.assign(q.data(), q.data() + q.size());
  impl_->null_count = static_cast<int>(q.cols());
  impl_->block_size = std::max(1, block_size);
}

void PetscSolver::do_analyze(const SpMat& A) {
  Impl& m = *impl_;
  const auto n = static_cast<PetscInt>(A.rows());
  const auto nnz = static_cast<std::size_t>(A.nonZeros());
  m.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t k = 0; k < nnz; ++k) ++m.row_ptr[A.innerIndexPtr()[k] + 1];
  for (PetscInt i = 0; i < n; ++i) m.row_ptr[i + 1] += m.row_ptr[i];
  m.col.assign(nnz, 0);
  m.val.assign(nnz, 0.0);
  m.csr_of.assign(nnz, 0);
  std::vector<PetscInt> next(m.row_ptr.begin(), m.row_ptr.end() - 1);
  for (PetscInt j = 0; j < n; ++j)  // columns in order: each CSR row's columns come sorted
    for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
      const PetscInt slot = next[A.innerIndexPtr()[k]]++;
      m.col[slot] = j;
      m.csr_of[k] = slot;
    }
  const bool null_fits = static_cast<PetscInt>(m.near_null.size()) == n * m.null_count;
  const std::vector<PetscScalar> none;
  const int null_count = null_fits ? m.null_count : 0;
  if (petsc::solves_are_shared()) {
    if (!m.shared) m.shared = std::make_unique<petsc::SharedSolver>(name(), m.prefix);
    m.shared->set_pattern(n, m.row_ptr, m.col, null_fits ? m.near_null : none, null_count,
                          m.block_size);
  } else {
    if (!m.local) m.local = std::make_unique<petsc::KspEngine>(PETSC_COMM_SELF, name(), m.prefix);
    m.local->set_pattern(n, m.row_ptr, m.col, null_fits ? m.near_null : none, null_count,
                         m.block_size);
  }
}

void PetscSolver::do_factorize(const SpMat& A) {
  Impl& m = *impl_;
  const auto nnz = static_cast<std::size_t>(A.nonZeros());
  for (std::size_t k = 0; k < nnz; ++k) m.val[m.csr_of[k]] = A.valuePtr()[k];
  if (m.shared)
    m.shared->factorize(m.val);
  else
    m.local->factorize(m.val.data());
}

void PetscSolver::do_solve(const Vec& b, Vec& x) const {
  Impl& m = *impl_;
  if (m.shared)
    m.shared->solve(b.data(), x.data());
  else
    m.local->solve(b.data(), x.data());
}

}  // namespace hygear::linsolve
