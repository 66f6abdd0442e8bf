// `hygear sweep`: a grid of case variants, each point a `hygear run` child process writing into
// <out>/points/<id>/, up to --jobs at a time. The sweep's plan (case, overrides, parameters,
// options) is kept in sweep_plan.json; a second call with the same plan resumes: points with a
// complete summary.json are kept, failed points too (unless --retry-failed), the rest run.
// sweep.csv is rewritten as points finish; summary.json is written last.
// Distributed (issue 13, item 5): --mpi hands the points out to MPI ranks, one at a time each,
// rank 0 keeping the plan and the tables; --slurm FILE writes a job array of --point tasks,
// each running one point, and --collect gathers the points' folders into the tables.
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "analyses/gear_system.hpp"
#include "analyses/sweep_grid.hpp"
#include "analyses/sweep_table.hpp"
#include "app/child_process.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "io/case_reader.hpp"
#include "output/atomic_file.hpp"
#include "output/json_file.hpp"
#include "parallel/mpi_session.hpp"

namespace hygear::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FNV-1a: a stable fingerprint of the case text, so a resumed sweep notices an edited case.
std::string fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ULL;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The last "error: ..." line a failed child printed, else a description of its exit.
std::string failure_message(const fs::path& log, const ChildExit& e) {
  std::istringstream in(read_file(log));
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("error: ", 0) == 0)
      last = line.substr(7);
    else if (line.rfind("numerical error: ", 0) == 0 || line.rfind("output error: ", 0) == 0)
      last = line;
  if (!last.empty()) return last;
  if (e.signal) return "killed by signal " + std::to_string(e.signal) + " (see log.txt)";
  return "exit code " + std::to_string(e.exit_code) + " (see log.txt)";
}

struct Sweep {
  fs::path dir;
  std::vector<SweepParameter> parameters;
  std::vector<SweepPointResult> points;
  std::vector<std::string> child_base;  ///< run CASE -q --set ... (without -o and point values)

  fs::path point_dir(const SweepPointResult& p) const { return dir / "points" / p.point.id(); }

  // A point finished earlier: a complete summary.json (ok) or an error.txt (failed).
  void load_previous(SweepPointResult& p, bool retry_failed) const {
    const fs::path d = point_dir(p);
    if (fs::exists(d / "summary.json")) {
      try {
        const nlohmann::json j = nlohmann::json::parse(read_file(d / "summary.json"));
        const bool stopped = j.value("interrupted", false) ||
                             (j.contains("dynamic") && j["dynamic"].value("interrupted", false));
        if (!stopped) {
          p.status = "ok";
          p.results = headline_results(j);
          return;
        }
      } catch (const nlohmann::json::exception&) {  // unreadable: run it again
      }
    }
    if (!retry_failed && fs::exists(d / "error.txt")) {
      p.status = "failed";
      p.error = read_file(d / "error.txt");
      while (!p.error.empty() && p.error.back() == '\n') p.error.pop_back();
    }
  }

  void fail(SweepPointResult& p, const std::string& why) const {
    p.status = "failed";
    p.error = why;
    std::error_code ec;
    fs::create_directories(point_dir(p), ec);
    output::write_text_atomic((point_dir(p) / "error.txt").string(), why + "\n");
  }

  void write_table() const { write_sweep_table((dir / "sweep.csv").string(), parameters, points); }

  // A point's child arguments: child_base, the point's absolute folder (the same on every
  // rank) and its values.
  std::vector<std::string> child_arguments(const SweepPointResult& p) const {
    std::vector<std::string> args = child_base;
    args.insert(args.end(), {"-o", fs::absolute(point_dir(p)).lexically_normal().string()});
    for (const std::string& s : point_overrides(parameters, p.point))
      args.insert(args.end(), {"--set", s});
    return args;
  }

  // The end of a point's child: ok with its summary.json, failed with its message, or cut by a
  // stop request (true: the point stays pending and runs again on resume).
  bool finish_point(SweepPointResult& p, const ChildExit& e, bool stopping,
                    const std::string& start_error) const {
    if (!start_error.empty()) {
      fail(p, start_error);
      return false;
    }
    const fs::path d = point_dir(p);
    const bool cut = e.exit_code == 130 || e.exit_code == 143 || e.exit_code == 129 ||
                     (stopping && e.signal != 0);
    if (cut) {
      std::error_code ec;
      fs::remove(d / "summary.json", ec);  // an interrupted point runs again on resume
    } else if (e.exit_code == 0) {
      try {
        p.results = headline_results(nlohmann::json::parse(read_file(d / "summary.json")));
        p.status = "ok";
      } catch (const nlohmann::json::exception&) {
        fail(p, "the point finished without a readable summary.json");
      }
    } else {
      fail(p, failure_message(d / "log.txt", e));
    }
    return cut;
  }
};

// Starts a point's child into its folder (args from Sweep::child_arguments; the same on every
// rank). Throws std::runtime_error when it cannot be started.
pid_t start_point(const std::string& exe, const std::vector<std::string>& args,
                  const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  fs::remove(dir / "summary.json", ec);
  fs::remove(dir / "error.txt", ec);
  return spawn_logged(exe, args, (dir / "log.txt").string(),
                      {"OMP_NUM_THREADS=1", "OPENBLAS_NUM_THREADS=1"});
}

// --- sweep --mpi: rank 0 hands out points, one at a time to each rank, and gathers them ------
// Messages (parallel::send_message / poll_message), fields separated by '\0':
//   work      0 -> worker  index, point folder, the child's arguments
//   interrupt 0 -> worker  the signal to forward to the worker's point
//   stop      0 -> worker  no more points: the worker returns
//   done      worker -> 0  index, exit code, signal, 1 if the worker itself was stopped, the
//                          error when the child could not be started
enum Tag : int { kWork = 1, kInterrupt = 2, kStop = 3, kDone = 4 };

std::string join_fields(const std::vector<std::string>& fields) {
  std::string text;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) text += '\0';
    text += fields[i];
  }
  return text;
}

std::vector<std::string> split_fields(const std::string& text) {
  std::vector<std::string> fields(1);
  for (char c : text)
    if (c == '\0')
      fields.emplace_back();
    else
      fields.back() += c;
  return fields;
}

// A worker rank (rank > 0): runs the points rank 0 sends, one at a time, as the same child
// process, and reports each exit; forwards a stop request (its own signal, or rank 0's) to its
// point. Never writes the sweep's tables.
int run_worker() {
  install_interrupt_handler();
  const std::string exe = self_executable();
  pid_t child = -1;
  std::string index;
  bool forwarded = false, stopping = false;
  auto report = [&](const std::string& i, const ChildExit& e, const std::string& error) {
    parallel::send_message(0, kDone,
                           join_fields({i, std::to_string(e.exit_code), std::to_string(e.signal),
                                        interrupted() ? "1" : "0", error}));
  };
  auto forward = [&](int signal) {
    if (child > 0 && !forwarded) interrupt_child(child, signal);
    forwarded = true;
  };
  while (true) {
    bool busy = false;
    if (interrupted()) forward(interrupt_signal());
    while (const auto m = parallel::poll_message()) {
      busy = true;
      if (m->tag == kWork) {
        const std::vector<std::string> f = split_fields(m->text);
        if (interrupted()) {  // stopping already: the point is handed back unrun
          ChildExit cut;
          cut.exit_code = interrupted_exit_code();
          report(f[0], cut, "");
          continue;
        }
        try {
          child = start_point(exe, {f.begin() + 2, f.end()}, f[1]);
          index = f[0];
          forwarded = false;
        } catch (const std::exception& e) {
          report(f[0], {}, e.what());
        }
      } else if (m->tag == kInterrupt) {
        forward(std::stoi(m->text));
      } else if (m->tag == kStop) {
        stopping = true;
        forward(SIGTERM);  // only when rank 0 ends early (an error): the point resumes later
      }
    }
    if (child > 0) {
      const ChildExit e = poll_child(child);
      if (e.pid > 0) {
        child = -1;
        busy = true;
        if (!stopping) report(index, e, "");
      }
    }
    if (stopping && child < 0) break;
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;  // the sweep's exit code is rank 0's (mpirun returns the first non-zero one)
}

// Rank 0's promise to the workers: they are told to stop once, when the points are done or
// when rank 0 leaves early (an input error before any point ran).
class Workers {
 public:
  ~Workers() { release(); }
  void release() noexcept {
    if (released_) return;
    released_ = true;
    for (int r = 1; r < parallel::size(); ++r) {
      try {
        parallel::send_message(r, kStop, "");
      } catch (const std::exception&) {  // MPI is failing: mpirun ends the job
      }
    }
  }

 private:
  bool released_ = false;
};

// Runs the queued points: up to local_jobs at a time as children of this process and, under
// --mpi, one on each worker rank, handed out as slots free up. Returns once every queued point
// ended or, after a stop request, once the running ones have stopped, with the number of points
// each rank ran to their end. tables: rewrite sweep.csv at least once a second.
std::vector<long> run_points(Sweep& sw, std::deque<std::size_t> queue, int local_jobs,
                             Progress* progress, bool tables) {
  const std::string exe = self_executable();
  const int ranks = parallel::size();
  std::vector<long> remote(static_cast<std::size_t>(ranks), -1);  // a worker's point, -1 idle
  std::vector<bool> retired(static_cast<std::size_t>(ranks), false);
  std::vector<long> ran(static_cast<std::size_t>(ranks), 0);
  std::map<pid_t, std::size_t> local;
  bool forwarded = false;
  long finished = 0;
  auto last_table = Clock::now();
  auto ended = [&](int rank, std::size_t i, const ChildExit& e, bool stopping,
                   const std::string& error) {
    if (sw.finish_point(sw.points[i], e, stopping, error)) {
      if (!interrupted() && stopping) queue.push_front(i);  // a worker stopped alone
    } else {
      ++ran[static_cast<std::size_t>(rank)];
      if (progress) progress->update(++finished, 0);  // interrupted points are not done
    }
    if (tables && Clock::now() - last_table > std::chrono::seconds(1)) {
      sw.write_table();
      last_table = Clock::now();
    }
  };
  while (true) {
    const bool stop = interrupted();
    if (stop && !forwarded) {  // the same signal, once; the loop then waits for every point
      for (const auto& [pid, i] : local) interrupt_child(pid, interrupt_signal());
      for (int r = 1; r < ranks; ++r)
        if (remote[r] >= 0)
          parallel::send_message(r, kInterrupt, std::to_string(interrupt_signal()));
      forwarded = true;
    }
    bool busy = false;
    while (!stop && static_cast<int>(local.size()) < local_jobs && !queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      const SweepPointResult& p = sw.points[i];
      try {
        local[start_point(exe, sw.child_arguments(p), sw.point_dir(p))] = i;
      } catch (const std::exception& e) {
        ended(0, i, {}, false, e.what());
      }
    }
    for (int r = 1; r < ranks && !stop && !queue.empty(); ++r) {
      if (remote[r] >= 0 || retired[r]) continue;
      const std::size_t i = queue.front();
      queue.pop_front();
      const SweepPointResult& p = sw.points[i];
      std::vector<std::string> f{std::to_string(i),
                                 fs::absolute(sw.point_dir(p)).lexically_normal().string()};
      for (std::string& a : sw.child_arguments(p)) f.push_back(std::move(a));
      parallel::send_message(r, kWork, join_fields(f));
      remote[r] = static_cast<long>(i);
    }
    while (const auto m = parallel::poll_message()) {
      if (m->tag != kDone || m->source <= 0 || m->source >= ranks) continue;
      busy = true;
      const std::vector<std::string> f = split_fields(m->text);
      if (f.size() < 5) continue;
      const auto i = static_cast<std::size_t>(std::stol(f[0]));
      remote[m->source] = -1;
      const bool worker_stopped = f[3] == "1";
      if (worker_stopped) retired[m->source] = true;  // no more points for it
      ChildExit e;
      e.exit_code = std::stoi(f[1]);
      e.signal = std::stoi(f[2]);
      ended(m->source, i, e, stop || worker_stopped, f[4]);
    }
    for (auto it = local.begin(); it != local.end();) {
      const ChildExit e = poll_child(it->first);
      if (e.pid <= 0) {
        ++it;
        continue;
      }
      const std::size_t i = it->second;
      it = local.erase(it);
      busy = true;
      ended(0, i, e, stop, "");
    }
    bool remote_busy = false;
    for (long r : remote) remote_busy = remote_busy || r >= 0;
    if (local.empty() && !remote_busy && (stop || queue.empty())) break;
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (progress) progress->finish(finished, 0);
  return ran;
}

// The plan that identifies a sweep; a folder holding another plan is not resumed.
nlohmann::json make_plan(const CommonOptions& opt, const std::string& case_file,
                         const std::vector<SweepParameter>& parameters) {
  nlohmann::json params = nlohmann::json::array();
  for (const SweepParameter& p : parameters)
    params.push_back({{"key", p.key}, {"values", p.values}});
  return {{"case_file", fs::absolute(case_file).lexically_normal().string()},
          {"case_fingerprint", fingerprint(read_file(case_file))},
          {"overrides", opt.overrides},
          {"parameters", params},
          {"analyses", opt.analyses},
          {"transient_options", transient_arguments(opt.transient)}};
}

void check_or_write_plan(const fs::path& dir, const nlohmann::json& plan, bool restart) {
  const fs::path file = dir / "sweep_plan.json";
  std::error_code ec;
  if (restart) {
    fs::remove_all(dir / "points", ec);
    fs::remove(dir / "sweep.csv", ec);
    fs::remove(file, ec);
  }
  if (fs::exists(file)) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(read_file(file));
    } catch (const nlohmann::json::exception&) {
    }
    if (old != plan) {
      std::string what = "the output folder holds a different sweep";
      if (old.is_object() && old.value("case_file", "") == plan["case_file"] &&
          old.value("case_fingerprint", "") != plan["case_fingerprint"])
        what += " (the case file changed since)";
      else
        what += " (case, --set, --param, --analyses or transient options differ)";
      throw InputError(file.string(), 0, "-o",
                       what + "; use another -o folder, or --restart to discard it");
    }
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output folder " + dir.string());
  output::write_json_atomic(file.string(), plan);
}

// Reads every pending point's case in this process: a point whose values the case rejects
// fails at once (its message goes to errors; all failing means a bad sweep, exit 2).
// only: that point alone (--point), else every pending one.
void validate_points(Sweep& sw, const CommonOptions& opt, std::vector<std::string>& errors,
                     long only = -1) {
  const bool was_quiet = log::quiet();
  log::set_quiet(true);
  for (SweepPointResult& p : sw.points) {
    if (p.status != "pending" || (only >= 0 && p.point.index != only)) continue;
    std::vector<std::string> ov = opt.overrides;
    for (const std::string& s : point_overrides(sw.parameters, p.point)) ov.push_back(s);
    try {
      io::Case c = io::read_case(opt.case_path, ov);
      GearSystem check(std::move(c.model));
    } catch (const std::exception& e) {
      p.status = "invalid";
      p.error = e.what();
      errors.push_back(p.error);
    }
  }
  log::set_quiet(was_quiet);
}

// --mpi, --slurm, --point and --collect are four ways to run a sweep: one at a time, and -j
// (this process's points at a time) with none of them.
void check_modes(const CommonOptions& opt) {
  const SweepOptions& so = opt.sweep;
  const int modes =
      int(so.mpi) + int(!so.slurm_script.empty()) + int(so.point >= 0) + int(so.collect);
  if (modes > 1)
    throw InputError("command line", 0,
                     so.mpi                     ? "--mpi"
                     : !so.slurm_script.empty() ? "--slurm"
                                                : "--point",
                     "--mpi, --slurm, --point and --collect are different ways to run a sweep: "
                     "give one of them");
  if (so.mpi && so.jobs > 0)
    throw InputError("command line", 0, "-j",
                     "-j does not apply with --mpi: every MPI rank runs one point at a time; "
                     "choose the number of ranks with mpirun -np K");
  if (modes > 0 && so.jobs > 0)
    throw InputError("command line", 0, "-j",
                     "-j does not apply with --slurm, --point or --collect: an array task runs "
                     "one point, --collect runs none");
  if (so.restart && (so.point >= 0 || so.collect))
    throw InputError("command line", 0, "--restart",
                     "--restart discards the sweep's folder: not with --point or --collect");
}

// A word for bash: as it is when it is plain, else single-quoted.
std::string shell_word(const std::string& w) {
  bool plain = !w.empty();
  for (char c : w)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string("/._-+=:,@%").find(c) != std::string::npos);
  if (plain) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The sweep's own options, for the array tasks and the collection: the same plan.
std::vector<std::string> sweep_arguments(const CommonOptions& opt, const std::string& case_file) {
  std::vector<std::string> a{"sweep", case_file};
  for (const std::string& s : opt.overrides) a.insert(a.end(), {"--set", s});
  for (const std::string& s : opt.sweep.parameters) a.insert(a.end(), {"--param", s});
  if (!opt.analyses.empty()) a.insert(a.end(), {"--analyses", opt.analyses});
  for (const std::string& t : transient_arguments(opt.transient)) a.push_back(t);
  return a;
}

std::string command_line(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) line += (line.empty() ? "" : " ") + shell_word(w);
  return line;
}

// Slurm's --array list: "0-3,5,7-9".
std::string array_ranges(const std::vector<int>& indices) {
  std::string list;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    list += (list.empty() ? "" : ",") + std::to_string(indices[i]);
    if (j > i) list += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return list;
}

// --slurm FILE: a batch script of one array task per pending point; each task runs
// `hygear sweep ... --point $SLURM_ARRAY_TASK_ID` (a point done meanwhile is skipped).
void write_slurm_script(const fs::path& file, const Sweep& sw, const CommonOptions& opt,
                        const std::string& exe, const std::string& case_file,
                        const std::string& case_name, const std::vector<int>& pending,
                        const std::string& collect) {
  const std::string out = fs::absolute(sw.dir).lexically_normal().string();
  std::vector<std::string> task = sweep_arguments(opt, case_file);
  task.insert(task.begin(), exe);
  if (opt.sweep.retry_failed) task.push_back("--retry-failed");
  std::error_code ec;
  fs::create_directories(sw.dir / "slurm", ec);  // Slurm does not create --output's folder
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# hygear sweep as a Slurm job array: one point per task (written by hygear sweep "
       "--slurm).\n"
    << "# The output folder must be on a filesystem that every node sees.\n"
    << "#   submit:  sbatch " << shell_word(fs::absolute(file).lexically_normal().string()) << "\n"
    << "#   collect: " << collect << "\n"
    << "#SBATCH --job-name=" << shell_word("hygear-" + case_name + "-sweep") << "\n"
    << "#SBATCH --array=" << array_ranges(pending) << "\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << shell_word(out + "/slurm/%A_%a.log") << "\n"
    << "set -eu\n"
    << "exec " << command_line(task) << " \\\n"
    << "  --point \"${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\" -o " << shell_word(out)
    << "\n";
  output::write_text_atomic(file.string(), s.str());
  fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
}

// summary.json and the closing lines; the exit code. jobs: points at a time (MPI ranks with
// --mpi, 0 for --collect). A collection with points not run yet exits 4 as with failed ones.
int finish_sweep(const Sweep& sw, const io::Case& base, const CommonOptions& opt, int jobs,
                 Clock::time_point started) {
  long ok = 0, failed = 0, left = 0;
  for (const SweepPointResult& p : sw.points) {
    ok += p.status == "ok";
    failed += p.status == "failed";
    left += p.status == "pending";
  }
  const bool was_interrupted = interrupted();
  nlohmann::json params = nlohmann::json::array();
  for (const SweepParameter& p : sw.parameters)
    params.push_back({{"key", p.key}, {"values", p.values}});
  const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
  nlohmann::json summary = {{"case", base.model.name},
                            {"case_file", base.file},
                            {"overrides", opt.overrides},
                            {"hygear_version", HYGEAR_VERSION},
                            {"sweep",
                             {{"parameters", params},
                              {"points", sw.points.size()},
                              {"ok", ok},
                              {"failed", failed},
                              {"pending", left},
                              {"interrupted", was_interrupted},
                              {"jobs", jobs},
                              {"elapsed_s", elapsed},
                              {"table", "sweep.csv"}}},
                            {"points", sweep_points_json(sw.parameters, sw.points)}};
  output::write_json_atomic((sw.dir / "summary.json").string(), summary);

  std::printf("sweep: %zu points: %ld ok, %ld failed, %ld not run%s\n", sw.points.size(), ok,
              failed, left, was_interrupted ? "  INTERRUPTED (run again to resume)" : "");
  int shown = 0;
  for (const SweepPointResult& p : sw.points)
    if (p.status == "failed" && shown++ < 10)
      std::printf("  %s failed: %s\n", p.point.id().c_str(), p.error.c_str());
  if (opt.sweep.collect && left > 0) {
    std::string ids;
    shown = 0;
    for (const SweepPointResult& p : sw.points)
      if (p.status == "pending" && shown++ < 10) ids += " " + p.point.id();
    std::printf("  not run yet (no complete summary.json):%s%s\n", ids.c_str(),
                left > 10 ? " ..." : "");
  }
  std::printf("results in %s (sweep.csv, summary.json, points/)\n", sw.dir.string().c_str());
  if (was_interrupted) return interrupted_exit_code();
  if (opt.sweep.collect && left > 0) return 4;
  return failed > 0 ? 4 : 0;
}

}  // namespace

int run_sweep(const CommonOptions& opt) {
  log::set_quiet(opt.quiet);
  const auto started = Clock::now();
  const SweepOptions& so = opt.sweep;
  if (so.mpi && !parallel::built_with_mpi())
    throw InputError("command line", 0, "--mpi",
                     "this HyGear was built without MPI (CMake option HYGEAR_WITH_PETSC=OFF, or "
                     "AUTO without PETSc and OpenMPI found): rebuild with -DHYGEAR_WITH_PETSC=ON, "
                     "or run the sweep with -j N or --slurm FILE");
  if (so.mpi && parallel::launched_by_mpi()) parallel::start_mpi();
  if (parallel::rank() != 0) {  // a worker: rank 0 checks, plans, reports and writes
    try {
      check_modes(opt);
    } catch (const InputError&) {
      return 2;  // rank 0 says why
    }
    return run_worker();
  }
  check_modes(opt);
  Workers workers;  // told to stop when rank 0 is done or leaves early
  Sweep sw;
  if (so.parameters.empty())
    throw InputError("command line", 0, "--param",
                     "a sweep needs at least one --param dotted.key=start:stop:count");
  for (const std::string& spec : so.parameters)
    sw.parameters.push_back(parse_sweep_parameter(spec));
  for (const SweepPoint& pt : sweep_grid(sw.parameters))
    sw.points.push_back({pt, "pending", {}, {}});

  const io::Case base = io::read_case(opt.case_path, opt.overrides);
  if (!opt.analyses.empty()) parse_analyses(opt.analyses);  // reject bad names before starting
  const AnalysisSettings& asked = base.analyses;
  if (opt.analyses.empty() && !asked.statics.requested && !asked.modal.requested &&
      !asked.transient.requested)
    throw InputError(base.file, 0, "analyses",
                     "the case asks for no analysis: give --analyses static,modal,transient or "
                     "add an analyses block");
  sw.dir = opt.out_dir.empty() ? "results/" + base.model.name + "-sweep" : opt.out_dir;
  const nlohmann::json plan = make_plan(opt, base.file, sw.parameters);
  const std::string case_file = plan["case_file"].get<std::string>();
  sw.child_base = {"run", case_file, "-q"};
  for (const std::string& s : opt.overrides)
    sw.child_base.insert(sw.child_base.end(), {"--set", s});
  if (!opt.analyses.empty())
    sw.child_base.insert(sw.child_base.end(), {"--analyses", opt.analyses});
  for (const std::string& a : transient_arguments(opt.transient)) sw.child_base.push_back(a);
  const std::string exe = self_executable();
  std::vector<std::string> collect_words = sweep_arguments(opt, case_file);
  collect_words.insert(collect_words.begin(), exe);
  collect_words.insert(collect_words.end(),
                       {"--collect", "-o", fs::absolute(sw.dir).lexically_normal().string()});
  const std::string collect = command_line(collect_words);

  if (so.collect) {  // runs nothing: the tables from the points' folders, as a resume reads them
    if (!fs::exists(sw.dir / "sweep_plan.json"))
      throw InputError("command line", 0, "--collect",
                       "no sweep in " + sw.dir.string() +
                           " (no sweep_plan.json): plan it with --slurm FILE or run it, with the "
                           "same -o");
    check_or_write_plan(sw.dir, plan, false);
    for (SweepPointResult& p : sw.points) sw.load_previous(p, false);
    sw.write_table();
    return finish_sweep(sw, base, opt, 0, started);
  }
  if (so.point >= 0) {
    const long n = static_cast<long>(sw.points.size());
    if (so.point >= n)
      throw InputError("command line", 0, "--point",
                       "point " + std::to_string(so.point) + " is out of range: the sweep has " +
                           std::to_string(n) + " points, 0 to " + std::to_string(n - 1));
    check_or_write_plan(sw.dir, plan, false);
    SweepPointResult& p = sw.points[static_cast<std::size_t>(so.point)];
    sw.load_previous(p, so.retry_failed);
    if (p.status != "pending") {
      log::info("sweep: point " + p.point.id() + " is done already (" + p.status + ")");
      return p.status == "ok" ? 0 : 4;
    }
    std::vector<std::string> errors;
    validate_points(sw, opt, errors, so.point);
    if (p.status == "invalid") {
      sw.fail(p, p.error);
    } else {
      log::info("sweep: point " + p.point.id() + " into " + sw.point_dir(p).string());
      install_interrupt_handler();
      run_points(sw, {static_cast<std::size_t>(so.point)}, 1, nullptr, false);
    }
    if (interrupted()) return interrupted_exit_code();
    if (p.status == "failed")
      std::printf("sweep: %s failed: %s\n", p.point.id().c_str(), p.error.c_str());
    if (p.status == "ok") std::printf("sweep: %s ok\n", p.point.id().c_str());
    return p.status == "ok" ? 0 : 4;
  }

  // Points already done are found only when the folder holds this very sweep.
  const bool resumable = !so.restart && fs::exists(sw.dir / "sweep_plan.json");
  if (resumable) check_or_write_plan(sw.dir, plan, false);
  if (resumable)
    for (SweepPointResult& p : sw.points) sw.load_previous(p, so.retry_failed);
  std::vector<std::string> errors;
  validate_points(sw, opt, errors);
  long pending = 0, done_before = 0;
  for (const SweepPointResult& p : sw.points) {
    pending += p.status == "pending";
    done_before += p.status == "ok" || p.status == "failed";
  }
  if (!errors.empty() && pending == 0 && done_before == 0)
    throw InputError("command line", 0, "--param",
                     "every point of the sweep is rejected by the case; the first: " + errors[0]);
  check_or_write_plan(sw.dir, plan, so.restart);
  std::error_code stale;  // summary.json is written last: its presence means the sweep ended
  fs::remove(sw.dir / "summary.json", stale);
  for (SweepPointResult& p : sw.points)
    if (p.status == "invalid") sw.fail(p, p.error);
  std::deque<std::size_t> queue;
  std::vector<int> pending_indices;
  for (const SweepPointResult& p : sw.points)
    if (p.status == "pending") {
      queue.push_back(static_cast<std::size_t>(p.point.index));
      pending_indices.push_back(p.point.index);
    }
  if (done_before > 0)
    log::info("sweep: resuming, " + std::to_string(done_before) + " of " +
              std::to_string(sw.points.size()) + " points done before");
  sw.write_table();

  if (!so.slurm_script.empty()) {
    if (pending_indices.empty()) {
      std::printf(
          "sweep: every point of %s is done: no job array to run (%s not written)\n"
          "collect with:\n  %s\n",
          sw.dir.string().c_str(), so.slurm_script.c_str(), collect.c_str());
      return 0;
    }
    write_slurm_script(so.slurm_script, sw, opt, exe, case_file, base.model.name, pending_indices,
                       collect);
    std::printf(
        "sweep: %ld of %zu points to run as a Slurm job array, one point per task, in %s\n"
        "submit with:\n  sbatch %s\nthen collect the results with:\n  %s\n",
        pending, sw.points.size(), sw.dir.string().c_str(), shell_word(so.slurm_script).c_str(),
        collect.c_str());
    return 0;
  }

  int jobs =
      so.jobs > 0 ? so.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (so.mpi) {
    jobs = parallel::size();
    if (!parallel::launched_by_mpi())
      log::info(
          "sweep: --mpi without an MPI launcher: 1 rank, one point at a time (start it "
          "with mpirun -np K for K ranks)");
    log::info("sweep: " + std::to_string(pending) + " points to run on " + std::to_string(jobs) +
              " MPI ranks, one point per rank at a time, in " + sw.dir.string() +
              " (a folder every rank sees)");
  } else {
    log::info("sweep: " + std::to_string(pending) + " points to run, " + std::to_string(jobs) +
              " at a time, in " + sw.dir.string());
  }

  install_interrupt_handler();
  Progress progress("sweep", static_cast<long>(pending), 0, "points");
  const std::vector<long> ran =
      run_points(sw, std::move(queue), so.mpi ? 1 : jobs, &progress, true);
  workers.release();
  if (so.mpi) {
    std::string counts;
    for (long n : ran) counts += " " + std::to_string(n);
    log::info("sweep: points run per rank:" + counts);
  }
  sw.write_table();
  return finish_sweep(sw, base, opt, jobs, started);
}

}  // namespace hygear::app
