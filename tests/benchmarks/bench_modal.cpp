// Modal benchmark driver for tests/benchmarks/bench_slepc_modal.sh: one eigen solve of a case
// per process (so that /usr/bin/time measures each method's peak memory on its own).
// Reads the case (with --set overrides), assembles K and M as compute_modes does (mean
// stiffnesses, initial configuration) and solves for the lowest COUNT modes with METHOD at
// compute_modes's shift -(2 pi 1 Hz)^2 and the default tolerance. Prints one line
//   dofs N setup_s T setup_peak_kB S rss_kB R solve_s T solve_peak_kB P method NAME hz f...
// with S the peak resident memory of the set-up, R the resident memory when the solve starts
// (VmRSS after malloc_trim) and P the peak during the solve (VmHWM, reset before it): P - R is
// the solver's own memory. METHOD none stops after the assembly and times the sparse Cholesky
// of M that both sparse paths start with (mass_check_s).
//
// Usage: hygear_bench_modal CASE METHOD COUNT [SOLVER] [--set key=value ...]
//   METHOD: dense | shift-invert | slepc | none;  SOLVER: the shift-invert backend (cholmod)
#include <malloc.h>

#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "analyses/gear_system.hpp"
#include "io/case_reader.hpp"
#include "modal/generalized_eigen.hpp"
#include "model/configuration.hpp"
#include "parallel/mpi_session.hpp"

using namespace hygear;

namespace {

// A field of /proc/self/status in kB ("VmRSS:", "VmHWM:").
long status_kb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::atol(line.c_str() + field.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: hygear_bench_modal CASE METHOD COUNT [SOLVER] [--set key=value ...]\n");
    return 2;
  }
  const std::string method = argv[2];
  std::string solver = "cholmod";
  std::vector<std::string> overrides;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc)
      overrides.push_back(argv[++i]);
    else
      solver = a;
  }
  try {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const GearSystem system(io::read_case(argv[1], overrides).model);
    const Assembler& as = system.assembler();
    SpMat K;
    as.assemble(as.elements(Configuration::initial(system.model())), K, nullptr);
    const double setup = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("dofs %d setup_s %.3f setup_peak_kB %ld", static_cast<int>(K.rows()), setup,
                status_kb("VmHWM:"));
    if (method == "none") {
      // What both sparse paths spend first: the sparse Cholesky of M that checks it is
      // positive definite (shift_invert_eigen.cpp, slepc_eigen.cpp).
      const auto t1 = Clock::now();
      Eigen::SimplicialLLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> mass_llt(as.mass());
      std::printf(" mass_check_s %.3f", std::chrono::duration<double>(Clock::now() - t1).count());
    } else {
      modal::EigenOptions o;
      o.method = method == "dense"          ? modal::EigenMethod::Dense
                 : method == "shift-invert" ? modal::EigenMethod::ShiftInvert
                 : method == "slepc"        ? modal::EigenMethod::Slepc
                                     : throw std::invalid_argument("unknown method " + method);
      o.count = std::stoi(argv[3]);
      o.solver = solver;
      o.shift = -std::pow(2 * kPi, 2);
      malloc_trim(0);  // the set-up's freed heap back to the system: RSS = live memory
      std::printf(" rss_kB %ld", status_kb("VmRSS:"));
      // VmHWM := VmRSS; this also resets the peak that getrusage (/usr/bin/time) reports.
      std::ofstream("/proc/self/clear_refs") << "5";
      const auto t1 = Clock::now();
      const modal::EigenResult r = modal::solve_generalized(K, as.mass(), o);
      const double solve = std::chrono::duration<double>(Clock::now() - t1).count();
      std::printf(" solve_s %.3f solve_peak_kB %ld method %s hz", solve, status_kb("VmHWM:"),
                  r.method.c_str());
      for (Eigen::Index j = 0; j < r.omega2.size(); ++j)
        std::printf(" %.12g", std::sqrt(std::max(r.omega2[j], 0.0)) / (2 * kPi));
    }
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hygear_bench_modal: %s\n", e.what());
    parallel::finish_mpi();
    return 1;
  }
  parallel::finish_mpi();
  return 0;
}
