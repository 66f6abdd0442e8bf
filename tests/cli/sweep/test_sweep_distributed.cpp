// Distributed sweeps (issue 13, item 5): `sweep --mpi` under mpirun and a Slurm job array of
// `--point` tasks gathered by `--collect` give the sweep.csv of a local `-j 2` sweep, byte for
// byte. sweep.csv holds the swept values, the status, the error and the points' own results
// (their static, modal and dynamic summary sections), none of which depends on where or when a
// point ran; the one timing among those (dynamic.vtk_write_s, the time spent writing VTK) is
// left out of the table, and the sweep's own (elapsed_s, jobs) are in summary.json only, whose
// points list is compared.
#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/input_errors/cli_helpers.hpp"
#include "support/gear_pair_case.hpp"
#include "support/mpirun.hpp"

using namespace hygear_cli_test;
using hygear::test::mpi_missing;
using hygear::test::mpirun;
using hygear::test::processes_with;

namespace {

// The single spur pair with statics, modes and a short transient writing VTK: 4 points in
// about a second.
std::string small_case() {
  return hygear::test::gear_pair_case(0.5, 0.1) +
         "analyses: {static: {}, modal: {}, transient: {duration: 0.1}}\n";
}

std::vector<std::string> small_sweep(const TempDir& dir) {
  return {"sweep",
          dir / "case.yaml",
          "-q",
          "--vtk-stride",
          "50",
          "--param",
          "loads.input.torque=500,1000",
          "--param",
          "meshes.mesh.damping_ratio=0.05,0.1"};
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// `sh -c line` with stdout and stderr captured, as run_cli does for hygear.
CliResult run_shell(const std::string& line, const TempDir& scratch) {
  CliResult r;
  const std::string out_file = scratch / "sh-stdout.txt", err_file = scratch / "sh-stderr.txt";
  r.command = line;
  const std::string cmd =
      "(" + line + ") >" + shell_quote(out_file) + " 2>" + shell_quote(err_file) + " </dev/null";
  const int status = std::system(cmd.c_str());
  if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  return r;
}

std::string quoted(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) line += (line.empty() ? "" : " ") + shell_quote(w);
  return line;
}

// summary.json's points (ids, values, status, results), the part that does not depend on how
// the sweep ran.
nlohmann::json summary_points(const std::string& folder) {
  return nlohmann::json::parse(read_text(folder + "/summary.json"))["points"];
}

// mpirun started by `sh -c 'exec mpirun ...'` in the background (its pid is mpirun's), output
// to a log file; a run the test left running is stopped as a scheduler would (SIGTERM).
class BackgroundMpirun {
 public:
  BackgroundMpirun(const std::string& line, const std::string& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string cmd = "exec " + line + " >" + shell_quote(log) + " 2>&1 </dev/null";
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~BackgroundMpirun() {
    if (pid_ > 0 && code_ < 0) signal(SIGTERM), wait();
  }
  BackgroundMpirun(const BackgroundMpirun&) = delete;
  BackgroundMpirun& operator=(const BackgroundMpirun&) = delete;
  void signal(int sig) { ::kill(pid_, sig); }
  int wait() {
    int status = 0;
    if (code_ < 0 && ::waitpid(pid_, &status, 0) == pid_)
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return code_;
  }

 private:
  pid_t pid_ = -1;
  int code_ = -1;
};

}  // namespace

TEST_CASE("sweep --mpi under mpirun -np 2 writes the sweep.csv of a -j 2 sweep",
          "[cli][sweep][mpi]") {
  const std::string missing = mpi_missing();
  if (!missing.empty()) {
    WARN("skipped: " << missing);
    return;
  }
  TempDir dir;
  write_text(dir / "case.yaml", small_case());
  const std::string local = dir / "local", mpi = dir / "mpi";
  const CliResult j2 = run_cli(with(small_sweep(dir), {"-j", "2", "-o", local}), dir);
  INFO(j2.err);
  REQUIRE(j2.exit_code == 0);
  std::vector<std::string> args = with(with({HYGEAR_CLI}, small_sweep(dir)), {"--mpi", "-o", mpi});
  args.erase(args.begin() + 3);  // without -q: the log lines
  const CliResult r = run_shell(mpirun(2) + " " + quoted(args), dir);
  INFO(r.command << "\n" << r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("4 points: 4 ok") != std::string::npos);
  CHECK(read_text(mpi + "/sweep.csv") == read_text(local + "/sweep.csv"));
  CHECK(summary_points(mpi) == summary_points(local));
  // The table has the dynamic results but not the VTK writing time, a timing of its run.
  const std::string header = read_text(mpi + "/sweep.csv").substr(0, 4096);
  CHECK(header.find("dynamic.dynamic_load_factor.mesh") != std::string::npos);
  CHECK(header.find("vtk_write_s") == std::string::npos);
  CHECK(read_text(mpi + "/points/p0001/summary.json").find("vtk_write_s") != std::string::npos);
  const nlohmann::json s = nlohmann::json::parse(read_text(mpi + "/summary.json"));
  CHECK(s["sweep"]["jobs"] == 2);  // the ranks
  // Rank 0 hands out one point to itself and one to rank 1 at once: both run points.
  const auto per_rank = r.err.find("sweep: points run per rank: ");
  REQUIRE(per_rank != std::string::npos);
  int first = -1, second = -1;
  REQUIRE(std::sscanf(r.err.c_str() + per_rank, "sweep: points run per rank: %d %d", &first,
                      &second) == 2);
  CHECK(first >= 1);
  CHECK(second >= 1);
  CHECK(first + second == 4);
}

TEST_CASE("sweep --mpi without mpirun runs on one rank and says so", "[cli][sweep][mpi]") {
  TempDir dir;
  write_text(dir / "case.yaml", small_case());
  const std::string local = dir / "local", mpi = dir / "mpi";
  REQUIRE(run_cli(with(small_sweep(dir), {"-j", "2", "-o", local}), dir).exit_code == 0);
  std::vector<std::string> args = with(small_sweep(dir), {"--mpi", "-o", mpi});
  args.erase(args.begin() + 2);  // without -q: the log line
  const CliResult r = run_cli(args, dir);
  INFO(r.out << r.err);
#if HYGEAR_HAVE_MPI
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("--mpi without an MPI launcher: 1 rank") != std::string::npos);
  CHECK(read_text(mpi + "/sweep.csv") == read_text(local + "/sweep.csv"));
#else
  expect_input_error(
      r, "error: command line: key '--mpi': ", {"built without MPI", "HYGEAR_WITH_PETSC"});
  CHECK_FALSE(fs::exists(mpi));
#endif
}

TEST_CASE("sweep --mpi with -j or with another way to run the sweep is an input error",
          "[cli][sweep][mpi]") {
  TempDir dir;
  write_text(dir / "case.yaml", small_case());
  const std::string out = dir / "sw";
  const CliResult j = run_cli(with(small_sweep(dir), {"--mpi", "-j", "2", "-o", out}), dir);
#if HYGEAR_HAVE_MPI
  expect_input_error(j, "error: command line: key '-j': ", {"--mpi", "mpirun -np"});
  expect_input_error(run_cli(with(small_sweep(dir), {"--mpi", "--collect", "-o", out}), dir),
                     "error: command line: key '--mpi': ", {"--slurm", "--point", "--collect"});
#else
  expect_input_error(j, "error: command line: key '--mpi': ", {"HYGEAR_WITH_PETSC"});
#endif
  expect_input_error(run_cli(with(small_sweep(dir), {"--point", "1", "-j", "2", "-o", out}), dir),
                     "error: command line: key '-j': ", {"--point"});
  expect_input_error(run_cli(with(small_sweep(dir), {"--collect", "--restart", "-o", out}), dir),
                     "error: command line: key '--restart': ", {"--collect"});
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a Slurm job array of --point tasks and --collect give the sweep.csv of -j 2",
          "[cli][sweep][slurm]") {
  TempDir dir;
  write_text(dir / "case.yaml", small_case());
  const std::string local = dir / "local", out = dir / "slurm", script = dir / "sweep.sbatch";
  REQUIRE(run_cli(with(small_sweep(dir), {"-j", "2", "-o", local}), dir).exit_code == 0);
  const CliResult plan = run_cli(with(small_sweep(dir), {"--slurm", script, "-o", out}), dir);
  INFO(plan.out << plan.err);
  REQUIRE(plan.exit_code == 0);
  CHECK(fs::exists(out + "/sweep_plan.json"));
  CHECK_FALSE(fs::exists(out + "/points/p0000/summary.json"));  // --slurm runs nothing
  const std::string text = read_text(script);
  INFO(text);
  CHECK(text.rfind("#!/bin/bash\n", 0) == 0);
  CHECK(text.find("\n#SBATCH --array=0-3\n") != std::string::npos);
  CHECK(text.find("\n#SBATCH --job-name=") != std::string::npos);
  CHECK(text.find("\n#SBATCH --cpus-per-task=1\n") != std::string::npos);
  CHECK(text.find("\n#SBATCH --output=" + out + "/slurm/%A_%a.log\n") != std::string::npos);
  CHECK(fs::is_directory(out + "/slurm"));                     // Slurm does not create it
  const std::string exe = fs::canonical(HYGEAR_CLI).string();  // the script's absolute path
  CHECK(text.find("exec " + exe + " sweep ") != std::string::npos);
  CHECK(text.find("--point \"${SLURM_ARRAY_TASK_ID") != std::string::npos);

  // The array's tasks, as Slurm would start them (bash, SLURM_ARRAY_TASK_ID set).
  for (int task = 0; task < 4; ++task) {
    const CliResult t = run_shell(
        "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " + shell_quote(script), dir);
    INFO("task " << task << ": " << t.out << t.err);
    CHECK(t.exit_code == 0);
    CHECK_FALSE(fs::exists(out + "/sweep.csv.part"));
    CHECK_FALSE(fs::exists(out + "/summary.json"));  // a task writes its point only
  }
  // The collection command printed by --slurm.
  const std::string marker = "then collect the results with:\n  ";
  const auto at = plan.out.find(marker);
  REQUIRE(at != std::string::npos);
  const std::string collect = plan.out.substr(
      at + marker.size(), plan.out.find('\n', at + marker.size()) - at - marker.size());
  CHECK(collect.find("--collect") != std::string::npos);
  const CliResult c = run_shell(collect, dir);
  INFO(c.out << c.err);
  CHECK(c.exit_code == 0);
  CHECK(c.out.find("4 points: 4 ok, 0 failed, 0 not run") != std::string::npos);
  CHECK(read_text(out + "/sweep.csv") == read_text(local + "/sweep.csv"));
  CHECK(summary_points(out) == summary_points(local));

  // A task whose point is done already runs nothing.
  const auto kept = fs::last_write_time(out + "/points/p0002/log.txt");
  const CliResult again = run_shell("SLURM_ARRAY_TASK_ID=2 bash " + shell_quote(script), dir);
  CHECK(again.exit_code == 0);
  CHECK(again.err.find("done already (ok)") != std::string::npos);
  CHECK(fs::last_write_time(out + "/points/p0002/log.txt") == kept);
}

TEST_CASE("sweep --point out of range and --collect with points not run", "[cli][sweep][slurm]") {
  TempDir dir;
  write_text(dir / "case.yaml", small_case());
  const std::string out = dir / "sw";
  expect_input_error(run_cli(with(small_sweep(dir), {"--point", "4", "-o", out}), dir),
                     "error: command line: key '--point': ", {"out of range", "4 points, 0 to 3"});
  CHECK_FALSE(fs::exists(out + "/points"));
  expect_input_error(run_cli(with(small_sweep(dir), {"--collect", "-o", out}), dir),
                     "error: command line: key '--collect': ", {"no sweep", "--slurm"});

  // Points 0 and 2 only: 1 and 3 are reported as pending, and the collection exits 4 (as a
  // sweep with failed points does: not every point has a result).
  for (const char* i : {"0", "2"}) {
    const CliResult t = run_cli(with(small_sweep(dir), {"--point", i, "-o", out}), dir);
    INFO(t.out << t.err);
    REQUIRE(t.exit_code == 0);
  }
  const CliResult c = run_cli(with(small_sweep(dir), {"--collect", "-o", out}), dir);
  INFO(c.out << c.err);
  CHECK(c.exit_code == 4);
  CHECK(c.out.find("4 points: 2 ok, 0 failed, 2 not run") != std::string::npos);
  CHECK(c.out.find("not run yet (no complete summary.json): p0001 p0003") != std::string::npos);
  const auto rows = csv_rows(read_text(out + "/sweep.csv"));
  REQUIRE(rows.size() == 5);
  const std::size_t st = column(rows[0], "status");
  CHECK(rows[1][st] == "ok");
  CHECK(rows[2][st] == "pending");
  CHECK(rows[3][st] == "ok");
  CHECK(rows[4][st] == "pending");
  const nlohmann::json s = nlohmann::json::parse(read_text(out + "/summary.json"));
  CHECK(s["sweep"]["pending"] == 2);
  CHECK(s["sweep"]["ok"] == 2);
  CHECK_FALSE(s["sweep"]["interrupted"].get<bool>());

  // The rest run by a plain resume; collecting again is then complete.
  REQUIRE(run_cli(with(small_sweep(dir), {"-j", "2", "-o", out}), dir).exit_code == 0);
  CHECK(run_cli(with(small_sweep(dir), {"--collect", "-o", out}), dir).exit_code == 0);

  // A point the case rejects fails as a task (exit 4, error.txt) and counts as failed.
  const std::string bad = dir / "bad";
  const std::vector<std::string> masses{"sweep", dir / "case.yaml", "-q", "--param",
                                        "bodies.pinion.mass=10,-1"};
  CHECK(run_cli(with(masses, {"--point", "1", "-o", bad}), dir).exit_code == 4);
  CHECK(fs::exists(bad + "/points/p0001/error.txt"));
  CHECK(run_cli(with(masses, {"--point", "0", "-o", bad}), dir).exit_code == 0);
  const CliResult cb = run_cli(with(masses, {"--collect", "-o", bad}), dir);
  CHECK(cb.exit_code == 4);
  CHECK(cb.out.find("p0001 failed") != std::string::npos);
}

namespace {

// A 4-point transient sweep --mpi on 2 ranks, sent SIGTERM while both ranks run a point: to
// "rank0", to the worker "rank1", or to "mpirun"; then checked against an uninterrupted -j 2
// sweep, after a resume where points were left.
void stop_mpi_sweep(const std::string& target) {
  const std::string missing = mpi_missing();
  if (!missing.empty()) {
    WARN("skipped: " << missing);
    return;
  }
  TempDir dir;
  const std::string file = dir / "case.yaml";
  // About 0.2 s per point: 500 s of a 25 Hz mesh, statistics of every 100th step.
  write_text(file, hygear::test::gear_pair_case(0.5, 0.1) +
                       "analyses: {transient: {duration: 500, output_stride: 100}}\n");
  const std::vector<std::string> sweep = {"sweep", file, "-q", "--param",
                                          "analyses.transient.skip=0,10,20,30"};
  const std::string whole = dir / "whole", cut = dir / "cut";
  REQUIRE(run_cli(with(sweep, {"-j", "2", "-o", whole}), dir).exit_code == 0);

  BackgroundMpirun run(
      mpirun(2) + " " + quoted(with(with({HYGEAR_CLI}, sweep), {"--mpi", "-o", cut})),
      dir / "log.txt");
  int rank_pid = -1;
  for (int i = 0; i < 3000 && !fs::exists(cut + "/points/p0001/transient_time_series.csv.part");
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  processes_with(cut + " ", target == "rank1" ? 1 : 0, &rank_pid);  // the ranks' own -o
  INFO("SIGTERM to " << target << ": " << read_text(dir / "log.txt"));
  REQUIRE(rank_pid > 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // both ranks run a point
  if (target == "mpirun")
    run.signal(SIGTERM);
  else
    ::kill(rank_pid, SIGTERM);
  const int rc = run.wait();
  INFO("mpirun exit " << rc << "; " << read_text(dir / "log.txt"));
  for (int i = 0; i < 300 && !processes_with(cut + "/points/").empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK(processes_with(cut + "/points/").empty());  // every point ended with the sweep
  if (target == "rank1") {  // its point went back to the queue; the exit code is rank 0's
    CHECK(rc == 0);
    CHECK(read_text(cut + "/sweep.csv") == read_text(whole + "/sweep.csv"));
    return;
  }
  if (target == "rank0") {  // rank 0 stopped the worker's point too and wrote the summary
    CHECK(rc == 143);
    const nlohmann::json s = nlohmann::json::parse(read_text(cut + "/summary.json"));
    CHECK(s["sweep"]["interrupted"].get<bool>());
    CHECK(s["sweep"]["pending"].get<int>() > 0);
  } else {
    CHECK(rc != 0);
  }
  const CliResult resumed = run_cli(with(sweep, {"-j", "2", "-o", cut}), dir);
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  CHECK(read_text(cut + "/sweep.csv") == read_text(whole + "/sweep.csv"));
}

}  // namespace

TEST_CASE("SIGTERM to rank 0 stops a sweep --mpi and the resumed sweep.csv is the whole one",
          "[cli][sweep][mpi][integrity]") {
  stop_mpi_sweep("rank0");
}

TEST_CASE("SIGTERM to a worker rank alone hands its point back and the sweep --mpi completes",
          "[cli][sweep][mpi][integrity]") {
  stop_mpi_sweep("rank1");
}

TEST_CASE("SIGTERM to mpirun stops a sweep --mpi and the folder resumes to the whole sweep.csv",
          "[cli][sweep][mpi][integrity]") {
  stop_mpi_sweep("mpirun");
}
