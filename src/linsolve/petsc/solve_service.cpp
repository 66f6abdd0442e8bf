#include "linsolve/petsc/solve_service.hpp"

#include <csignal>
#include <map>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "linsolve/petsc/petsc_context.hpp"
#include "linsolve/petsc/row_partition.hpp"
#include "parallel/mpi_session.hpp"

namespace hygear::linsolve::petsc {

namespace {

// What rank 0 asks of the other ranks; each is followed by its data (see the serve loop).
enum Operation : long long { kCreate = 1, kPattern, kFactorize, kSolve, kDestroy, kExit };

struct Service {
  MPI_Comm comm = MPI_COMM_NULL;  ///< a duplicate of MPI_COMM_WORLD: the service's messages
  int rank = 0, size = 1;         ///< never mix with PETSc's
  bool running = false;           ///< rank 0: the other ranks are serving
  int next_id = 0;
};

Service& service() {
  static Service s;
  return s;
}

// The operation header, from rank 0 to all: {operation, solver id, two arguments}.
struct Header {
  long long op = 0, id = 0, a = 0, b = 0;
};

Header broadcast(Header h) {
  long long words[4] = {h.op, h.id, h.a, h.b};
  MPI_Bcast(words, 4, MPI_LONG_LONG, 0, service().comm);
  return {words[0], words[1], words[2], words[3]};
}

// After an operation every rank reports its outcome (failure: its message, empty when it
// succeeded). Rank 0 throws the lowest failing rank's message; the others return.
void agree(const std::string& failure) {
  const Service& s = service();
  const int mine = failure.empty() ? s.size : s.rank;
  int lowest = s.size;
  MPI_Allreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, s.comm);
  if (lowest == s.size) return;
  std::string message = failure;
  if (lowest != 0) {
    if (s.rank == lowest) {
      const int length = static_cast<int>(message.size());
      MPI_Send(&length, 1, MPI_INT, 0, 1, s.comm);
      MPI_Send(message.data(), length, MPI_CHAR, 0, 2, s.comm);
    } else if (s.rank == 0) {
      int length = 0;
      MPI_Recv(&length, 1, MPI_INT, lowest, 1, s.comm, MPI_STATUS_IGNORE);
      message.assign(static_cast<std::size_t>(length), ' ');
      MPI_Recv(message.data(), length, MPI_CHAR, lowest, 2, s.comm, MPI_STATUS_IGNORE);
      message += " (on rank " + std::to_string(lowest) + ")";
    }
  }
  if (s.rank == 0) throw NumericalError(message);
}

// Runs a rank's part of an operation and turns an exception into its failure message.
template <typename Work>
std::string attempt(Work&& work) {
  try {
    work();
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

// Rank 0 hands each rank its block of `whole` ([first[r], first[r] + count[r])); the others
// receive theirs into `part` (resized). Rank 0's block stays where it is.
template <typename T>
void scatter(const T* whole, const std::vector<int>& first, const std::vector<int>& count,
             std::vector<T>& part, MPI_Datatype type) {
  const Service& s = service();
  if (s.rank == 0) {
    int own = 0;  // the count each rank receives first, so that it can size its buffer
    MPI_Scatter(count.data(), 1, MPI_INT, &own, 1, MPI_INT, 0, s.comm);
    MPI_Scatterv(whole, count.data(), first.data(), type, MPI_IN_PLACE, 0, type, 0, s.comm);
    return;
  }
  int mine = 0;
  MPI_Scatter(nullptr, 1, MPI_INT, &mine, 1, MPI_INT, 0, s.comm);
  part.resize(static_cast<std::size_t>(mine));
  MPI_Scatterv(nullptr, nullptr, nullptr, type, part.data(), mine, type, 0, s.comm);
}

void stop_service() {
  Service& s = service();
  if (!s.running) return;
  broadcast({kExit, 0, 0, 0});
  s.running = false;
}

// The other ranks' side: the engines mirroring rank 0's solvers, driven by its operations.
void serve() {
  // mpirun and schedulers signal every rank (SIGINT, SIGTERM, SIGHUP): stopping is rank 0's to
  // do, between steps with complete outputs, after which it releases the others (kExit).
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_IGN);
  const Service& s = service();
  std::map<long long, std::unique_ptr<KspEngine>> engines;
  std::vector<PetscInt> row_ptr, col;
  std::vector<PetscScalar> values, null_space, b, x;
  for (;;) {
    const Header h = broadcast({});
    if (h.op == kExit) return;
    std::string failure;
    switch (h.op) {
      case kCreate: {
        std::vector<char> names;
        scatter<char>(nullptr, {}, {}, names, MPI_CHAR);
        const std::string text(names.begin(), names.end());
        const auto cut = text.find('\n');
        failure = attempt([&] {
          engines[h.id] = std::make_unique<KspEngine>(PETSC_COMM_WORLD, text.substr(0, cut),
                                                      text.substr(cut + 1));
        });
        break;
      }
      case kPattern: {
        scatter<PetscInt>(nullptr, {}, {}, row_ptr, MPIU_INT);
        scatter<PetscInt>(nullptr, {}, {}, col, MPIU_INT);
        scatter<PetscScalar>(nullptr, {}, {}, null_space, MPIU_SCALAR);
        const int null_count = static_cast<int>((h.b >> 16) & 0xffff);
        const int block_size = static_cast<int>(h.b & 0xffff);
        failure = attempt([&] {
          engines.at(h.id)->set_pattern(static_cast<PetscInt>(h.a), row_ptr, col, null_space,
                                        null_count, block_size);
        });
        break;
      }
      case kFactorize:
        scatter<PetscScalar>(nullptr, {}, {}, values, MPIU_SCALAR);
        failure = attempt([&] { engines.at(h.id)->factorize(values.data()); });
        break;
      case kSolve: {
        scatter<PetscScalar>(nullptr, {}, {}, b, MPIU_SCALAR);
        x.assign(b.size(), 0.0);
        failure = attempt([&] { engines.at(h.id)->solve(b.data(), x.data()); });
        MPI_Gatherv(x.data(), static_cast<int>(x.size()), MPIU_SCALAR, nullptr, nullptr, nullptr,
                    MPIU_SCALAR, 0, s.comm);
        break;
      }
      case kDestroy:
        engines.erase(h.id);
        continue;  // no report: rank 0 does not wait in a destructor
      default:
        failure = "unknown operation " + std::to_string(h.op);
    }
    agree(failure);
  }
}

}  // namespace

bool share_solves() {
  parallel::start_mpi();
  initialize();  // PetscInitialize is collective: every rank starts PETSc here
  Service& s = service();
  if (s.comm != MPI_COMM_NULL) return false;
  MPI_Comm_dup(MPI_COMM_WORLD, &s.comm);
  MPI_Comm_rank(s.comm, &s.rank);
  MPI_Comm_size(s.comm, &s.size);
  if (s.size == 1) return false;
  if (s.rank != 0) {
    serve();
    return true;
  }
  s.running = true;
  parallel::at_finish(stop_service);  // before PetscFinalize, registered at initialize()
  return false;
}

bool solves_are_shared() {
  return service().running;
}

int shared_solver_count() {
  return service().running ? service().next_id : 0;
}

SharedSolver::SharedSolver(std::string who, std::string prefix)
    : id_(service().next_id++), who_(std::move(who)) {
  const std::string text = who_ + "\n" + prefix;
  const Service& s = service();
  broadcast({kCreate, id_, 0, 0});
  const std::vector<int> count(static_cast<std::size_t>(s.size), static_cast<int>(text.size()));
  std::vector<int> first(count.size(), 0);  // every rank gets the whole text
  std::vector<char> unused;
  scatter(text.data(), first, count, unused, MPI_CHAR);
  agree(attempt([&] { engine_ = std::make_unique<KspEngine>(PETSC_COMM_WORLD, who_, prefix); }));
}

SharedSolver::~SharedSolver() {
  if (!service().running) return;  // MPI has ended: nothing left to release on the others
  broadcast({kDestroy, id_, 0, 0});
  engine_.reset();  // collective, like the others' erase
}

void SharedSolver::set_pattern(PetscInt n, const std::vector<PetscInt>& row_ptr,
                               const std::vector<PetscInt>& col,
                               const std::vector<PetscScalar>& near_null, int null_count,
                               int block_size) {
  const Service& s = service();
  const auto ranks = static_cast<std::size_t>(s.size);
  // The rows renumbered part by part (PETSc's partitioner), so that each rank's is a block.
  const int bs = block_size > 1 && n % block_size == 0 ? block_size : 1;
  RowPartition partition = partition_rows(n, row_ptr, col, bs, s.size, who_);
  std::vector<PetscInt> new_ptr, new_col;
  renumber_pattern(partition, row_ptr, col, new_ptr, new_col, slot_of_);
  old_of_new_ = std::move(partition.old_of_new);
  first_row_ = std::move(partition.first_row);
  values_.assign(new_col.size(), 0.0);
  b_.assign(static_cast<std::size_t>(n), 0.0);
  x_.assign(static_cast<std::size_t>(n), 0.0);
  row_count_.assign(ranks, 0);
  nnz_count_.assign(ranks, 0);
  nnz_first_.assign(ranks, 0);
  for (std::size_t r = 0; r < ranks; ++r) {
    row_count_[r] = first_row_[r + 1] - first_row_[r];
    nnz_first_[r] = static_cast<int>(new_ptr[static_cast<std::size_t>(first_row_[r])]);
    nnz_count_[r] =
        static_cast<int>(new_ptr[static_cast<std::size_t>(first_row_[r + 1])]) - nnz_first_[r];
  }
  // Each rank's row pointers start at 0 (m + 1 of them), its near-null rows column by column.
  std::vector<PetscInt> local_ptr;
  std::vector<PetscScalar> local_null;
  std::vector<int> ptr_first(ranks), ptr_count(ranks), null_first(ranks), null_count_of(ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    ptr_first[r] = static_cast<int>(local_ptr.size());
    ptr_count[r] = row_count_[r] + 1;
    for (int i = first_row_[r]; i <= first_row_[r + 1]; ++i)
      local_ptr.push_back(new_ptr[static_cast<std::size_t>(i)] - nnz_first_[r]);
    null_first[r] = static_cast<int>(local_null.size());
    null_count_of[r] = row_count_[r] * null_count;
    for (int c = 0; c < null_count; ++c)
      for (int i = first_row_[r]; i < first_row_[r + 1]; ++i)
        local_null.push_back(near_null[static_cast<std::size_t>(c) * n + old_of_new_[i]]);
  }
  const long long packed = (static_cast<long long>(null_count) << 16) | bs;
  broadcast({kPattern, id_, n, packed});
  std::vector<PetscInt> unused_int;
  std::vector<PetscScalar> unused_scalar;
  scatter(local_ptr.data(), ptr_first, ptr_count, unused_int, MPIU_INT);
  scatter(new_col.data(), nnz_first_, nnz_count_, unused_int, MPIU_INT);
  scatter(local_null.data(), null_first, null_count_of, unused_scalar, MPIU_SCALAR);
  agree(attempt([&] {
    engine_->set_pattern(
        n, std::vector<PetscInt>(local_ptr.begin(), local_ptr.begin() + ptr_count[0]),
        std::vector<PetscInt>(new_col.begin(), new_col.begin() + nnz_count_[0]),
        std::vector<PetscScalar>(local_null.begin(), local_null.begin() + null_count_of[0]),
        null_count, bs);
  }));
}

void SharedSolver::factorize(const std::vector<PetscScalar>& values) {
  broadcast({kFactorize, id_, 0, 0});
  for (std::size_t k = 0; k < values_.size(); ++k) values_[k] = values[slot_of_[k]];
  std::vector<PetscScalar> unused;
  scatter(values_.data(), nnz_first_, nnz_count_, unused, MPIU_SCALAR);
  agree(attempt([&] { engine_->factorize(values_.data()); }));
}

void SharedSolver::solve(const PetscScalar* b, PetscScalar* x) {
  const Service& s = service();
  broadcast({kSolve, id_, 0, 0});
  for (std::size_t r = 0; r < b_.size(); ++r) b_[r] = b[old_of_new_[r]];
  std::vector<PetscScalar> unused;
  scatter(b_.data(), first_row_, row_count_, unused, MPIU_SCALAR);
  const std::string failure = attempt([&] { engine_->solve(b_.data(), x_.data()); });
  MPI_Gatherv(MPI_IN_PLACE, 0, MPIU_SCALAR, x_.data(), row_count_.data(), first_row_.data(),
              MPIU_SCALAR, 0, s.comm);
  for (std::size_t r = 0; r < x_.size(); ++r) x[old_of_new_[r]] = x_[r];
  agree(failure);
}

}  // namespace hygear::linsolve::petsc
