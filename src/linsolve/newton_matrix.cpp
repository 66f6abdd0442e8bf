#include "linsolve/newton_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"

namespace hygear::linsolve {

namespace {
// Woodbury capacitance matrices with a smaller reciprocal condition number are refused.
constexpr double kMinCapacitanceRcond = 1e-12;
// Eigenvalues of a W_e below this fraction of its largest are dropped.
constexpr double kRankDrop = 1e-14;
// Distinct (m, c, k) kept with their J0 (and factor).
constexpr std::size_t kCachedBases = 4;
}  // namespace

Strategy parse_strategy(const std::string& name) {
  if (name == "auto") return Strategy::Auto;
  if (name == "dense") return Strategy::Dense;
  if (name == "refactor") return Strategy::Refactor;
  if (name == "low-rank") return Strategy::LowRank;
  throw std::invalid_argument("unknown solver strategy '" + name +
                              "' (valid: auto, dense, refactor, low-rank)");
}

const char* strategy_name(Strategy s) {
  switch (s) {
    case Strategy::Auto:
      return "auto";
    case Strategy::Dense:
      return "dense";
    case Strategy::Refactor:
      return "refactor";
    case Strategy::LowRank:
      return "low-rank";
  }
  return "?";
}

std::vector<std::string> strategy_names() {
  return {"auto", "dense", "refactor", "low-rank"};
}

struct NewtonMatrix::Base {
  double m = 0, c = 0, k = 0;
  SpMat J0;                               ///< refactor, low-rank
  Mat J0_dense;                           ///< dense
  std::unique_ptr<SparseSolver> solver;   ///< low-rank: the factor of J0
  std::unique_ptr<LowRankUpdate> update;  ///< low-rank
};

NewtonMatrix::NewtonMatrix(const SpMat& M, const SpMat& C0, const SpMat& K0,
                           std::vector<int> support, Strategy strategy, const std::string& solver,
                           bool symmetric)
    : n_(static_cast<int>(M.rows())),
      strategy_(strategy),
      solver_name_(solver),
      symmetric_(symmetric),
      support_(std::move(support)),
      M_(M),
      C0_(C0),
      K0_(K0) {
  if (M_.nonZeros() != K0_.nonZeros() || C0_.nonZeros() != K0_.nonZeros())
    throw std::logic_error("NewtonMatrix: M, C0 and K0 must share one pattern");
  if (strategy_ == Strategy::Auto)
    strategy_ = n_ <= kDenseMaxDofs ? Strategy::Dense : Strategy::LowRank;
  if (strategy_ == Strategy::Dense) {
    J_dense_.resize(n_, n_);
    lu_ = Eigen::PartialPivLU<Mat>(n_);
    use_lu_ = !symmetric_;
  }
  if (strategy_ == Strategy::Refactor) {
    solver_ = make_solver(solver_name_);
    J_ = K0_;
  }
  if (strategy_ == Strategy::LowRank) make_solver(solver_name_);  // reject a bad name now
}

NewtonMatrix::~NewtonMatrix() = default;

void NewtonMatrix::set_near_null_space(Mat modes, int block_size) {
  near_null_ = std::move(modes);
  near_null_block_ = block_size;
  if (solver_) solver_->set_near_null_space(near_null_, near_null_block_);
}

int NewtonMatrix::update_rank() const {
  return strategy_ == Strategy::LowRank && current_ ? current_->update->rank() : 0;
}

NewtonMatrix::Base& NewtonMatrix::base_for(double m, double c, double k) {
  for (std::size_t i = 0; i < bases_.size(); ++i)
    if (bases_[i]->m == m && bases_[i]->c == c && bases_[i]->k == k) {
      std::rotate(bases_.begin(), bases_.begin() + static_cast<long>(i),
                  bases_.begin() + static_cast<long>(i) + 1);
      return *bases_.front();
    }
  auto b = std::make_unique<Base>();
  b->m = m, b->c = c, b->k = k;
  b->J0 = K0_;  // values m M + c C0 + k K0 on the shared pattern
  {
    double* v = b->J0.valuePtr();
    const double *mv = M_.valuePtr(), *cv = C0_.valuePtr(), *kv = K0_.valuePtr();
    for (Eigen::Index i = 0; i < K0_.nonZeros(); ++i) v[i] = m * mv[i] + c * cv[i] + k * kv[i];
  }
  if (strategy_ == Strategy::Dense) b->J0_dense = Mat(b->J0);
  if (strategy_ == Strategy::LowRank) {
    b->solver = make_solver(solver_name_);
    if (near_null_.size() > 0) b->solver->set_near_null_space(near_null_, near_null_block_);
    try {
      b->solver->analyze_pattern(b->J0);
      b->solver->factorize(b->J0);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string("time-invariant part J0 of the Newton matrix: ") + e.what());
    }
    ++factorizations_;
    // A solve with J0 sweeps its factor forward and backward: about 4 nnz(J0) with fill-in
    // (measured on the gearbox with a 3036-DOF line: applying Z then beats a second solve).
    b->update = std::make_unique<LowRankUpdate>(n_, support_, 4.0 * b->J0.nonZeros());
    b->update->set_base(*b->solver, b->J0);
  }
  if (bases_.size() >= kCachedBases) bases_.pop_back();
  bases_.insert(bases_.begin(), std::move(b));
  return *bases_.front();
}

void NewtonMatrix::begin(double m, double c, double k) {
  current_ = &base_for(m, c, k);
  switch (strategy_) {
    case Strategy::Dense:
      J_dense_ = current_->J0_dense;
      break;
    case Strategy::Refactor:
      std::copy(current_->J0.valuePtr(), current_->J0.valuePtr() + current_->J0.nonZeros(),
                J_.valuePtr());
      break;
    default:
      current_->update->clear();
  }
}

void NewtonMatrix::add_rank_one(const std::vector<int>& dofs, const std::vector<int>& slots,
                                const Vec& g, double alpha) {
  if (alpha == 0) return;
  const int d = static_cast<int>(dofs.size());
  switch (strategy_) {
    case Strategy::Dense:
      for (int j = 0; j < d; ++j)
        for (int i = 0; i < d; ++i) J_dense_(dofs[i], dofs[j]) += alpha * g(i) * g(j);
      break;
    case Strategy::Refactor: {
      double* v = J_.valuePtr();
      for (int j = 0; j < d; ++j)
        for (int i = 0; i < d; ++i) v[slots[j * d + i]] += alpha * g(i) * g(j);
      break;
    }
    default:
      current_->update->add_rank_one(dofs, g, alpha);
  }
}

void NewtonMatrix::add_block(const std::vector<int>& dofs, const std::vector<int>& slots,
                             const Mat& W) {
  const int d = static_cast<int>(dofs.size());
  switch (strategy_) {
    case Strategy::Dense:
      for (int j = 0; j < d; ++j)
        for (int i = 0; i < d; ++i) J_dense_(dofs[i], dofs[j]) += W(i, j);
      break;
    case Strategy::Refactor: {
      double* v = J_.valuePtr();
      for (int j = 0; j < d; ++j)
        for (int i = 0; i < d; ++i) v[slots[j * d + i]] += W(i, j);
      break;
    }
    default:
      current_->update->add(dofs, W, kRankDrop);
  }
}

void NewtonMatrix::factor() {
  switch (strategy_) {
    case Strategy::Dense:
      if (!use_lu_) {
        if (cholesky_.factor(J_dense_)) break;
        use_lu_ = true;  // not positive definite (e.g. centripetal softening): LU from now on
      }
      lu_.compute(J_dense_);
      if (!(lu_.rcond() > 1e-15)) throw NumericalError("dense Newton matrix is singular");
      break;
    case Strategy::Refactor:
      if (!analysed_) solver_->analyze_pattern(J_), analysed_ = true;
      solver_->factorize(J_);
      break;
    default: {
      const double rc = current_->update->factor();
      if (!(rc >= kMinCapacitanceRcond)) {
        std::ostringstream msg;
        msg << "low-rank update (rank " << current_->update->rank()
            << ") has an ill-conditioned capacitance matrix (rcond " << rc
            << "); use the refactor strategy";
        throw NumericalError(msg.str());
      }
    }
  }
  if (strategy_ != Strategy::LowRank) ++factorizations_;
}

void NewtonMatrix::solve(const Vec& b, Vec& x) const {
  switch (strategy_) {
    case Strategy::Dense:
      if (use_lu_)
        x.noalias() = lu_.solve(b);
      else
        cholesky_.solve(b, x);
      break;
    case Strategy::Refactor:
      solver_->solve(b, x);
      break;
    default:
      current_->update->solve(b, x);
      if (!x.allFinite()) throw NumericalError("low-rank solve is not finite");
  }
}

}  // namespace hygear::linsolve
