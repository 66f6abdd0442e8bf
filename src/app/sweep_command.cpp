// `hygear sweep`: a grid of case variants, each point a `hygear run` child process writing into
// <out>/points/<id>/, up to --jobs at a time. The sweep's plan (case, overrides, parameters,
// options) is kept in sweep_plan.json; a second call with the same plan resumes: points with a
// complete summary.json are kept, failed points too (unless --retry-failed), the rest run.
// sweep.csv is rewritten as points finish; summary.json is written last.
#include <chrono>
#include <cstdio>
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
};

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
void validate_points(Sweep& sw, const CommonOptions& opt, std::vector<std::string>& errors) {
  const bool was_quiet = log::quiet();
  log::set_quiet(true);
  for (SweepPointResult& p : sw.points) {
    if (p.status != "pending") continue;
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

}  // namespace

int run_sweep(const CommonOptions& opt) {
  log::set_quiet(opt.quiet);
  const auto started = Clock::now();
  Sweep sw;
  if (opt.sweep.parameters.empty())
    throw InputError("command line", 0, "--param",
                     "a sweep needs at least one --param dotted.key=start:stop:count");
  for (const std::string& spec : opt.sweep.parameters)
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
  sw.child_base = {"run", plan["case_file"].get<std::string>(), "-q"};
  for (const std::string& s : opt.overrides)
    sw.child_base.insert(sw.child_base.end(), {"--set", s});
  if (!opt.analyses.empty())
    sw.child_base.insert(sw.child_base.end(), {"--analyses", opt.analyses});
  for (const std::string& a : transient_arguments(opt.transient)) sw.child_base.push_back(a);

  // Points already done are found only when the folder holds this very sweep.
  const bool resumable = !opt.sweep.restart && fs::exists(sw.dir / "sweep_plan.json");
  if (resumable) check_or_write_plan(sw.dir, plan, false);
  if (resumable)
    for (SweepPointResult& p : sw.points) sw.load_previous(p, opt.sweep.retry_failed);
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
  check_or_write_plan(sw.dir, plan, opt.sweep.restart);
  std::error_code stale;  // summary.json is written last: its presence means the sweep ended
  fs::remove(sw.dir / "summary.json", stale);
  for (SweepPointResult& p : sw.points)
    if (p.status == "invalid") sw.fail(p, p.error);

  const int jobs = opt.sweep.jobs > 0
                       ? opt.sweep.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (done_before > 0)
    log::info("sweep: resuming, " + std::to_string(done_before) + " of " +
              std::to_string(sw.points.size()) + " points done before");
  log::info("sweep: " + std::to_string(pending) + " points to run, " + std::to_string(jobs) +
            " at a time, in " + sw.dir.string());
  sw.write_table();

  const std::string exe = self_executable();
  install_interrupt_handler();
  Progress progress("sweep", static_cast<long>(pending), 0, "points");
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  long finished = 0;
  bool forwarded = false;
  auto last_table = Clock::now();
  while (true) {
    const bool stop = interrupted();
    if (stop && !forwarded) {  // the same signal, once; the loop then waits for every point
      for (const auto& [pid, i] : running) interrupt_child(pid, interrupt_signal());
      forwarded = true;
    }
    while (!stop && static_cast<int>(running.size()) < jobs && next < sw.points.size()) {
      SweepPointResult& p = sw.points[next];
      if (p.status != "pending") {
        ++next;
        continue;
      }
      const fs::path d = sw.point_dir(p);
      std::error_code ec;
      fs::create_directories(d, ec);
      fs::remove(d / "summary.json", ec);
      fs::remove(d / "error.txt", ec);
      std::vector<std::string> args = sw.child_base;
      args.insert(args.end(), {"-o", d.string()});
      for (const std::string& s : point_overrides(sw.parameters, p.point))
        args.insert(args.end(), {"--set", s});
      try {
        running[spawn_logged(exe, args, (d / "log.txt").string(),
                             {"OMP_NUM_THREADS=1", "OPENBLAS_NUM_THREADS=1"})] = next;
      } catch (const std::exception& e) {
        sw.fail(p, e.what());
      }
      ++next;
    }
    if (running.empty() && (stop || next >= sw.points.size())) break;
    const ChildExit e = poll_finished_child();
    if (e.pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = running.find(e.pid);
    if (it == running.end()) continue;
    SweepPointResult& p = sw.points[it->second];
    running.erase(it);
    const fs::path d = sw.point_dir(p);
    const bool cut =
        e.exit_code == 130 || e.exit_code == 143 || e.exit_code == 129 || (stop && e.signal != 0);
    if (cut) {
      std::error_code ec;
      fs::remove(d / "summary.json", ec);  // an interrupted point runs again on resume
    } else if (e.exit_code == 0) {
      try {
        p.results = headline_results(nlohmann::json::parse(read_file(d / "summary.json")));
        p.status = "ok";
      } catch (const nlohmann::json::exception&) {
        sw.fail(p, "the point finished without a readable summary.json");
      }
    } else {
      sw.fail(p, failure_message(d / "log.txt", e));
    }
    if (!cut) progress.update(++finished, 0);  // interrupted points are not done
    if (Clock::now() - last_table > std::chrono::seconds(1)) {
      sw.write_table();
      last_table = Clock::now();
    }
  }
  progress.finish(finished, 0);
  sw.write_table();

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
  std::printf("results in %s (sweep.csv, summary.json, points/)\n", sw.dir.string().c_str());
  if (was_interrupted) return interrupted_exit_code();
  return failed > 0 ? 4 : 0;
}

}  // namespace hygear::app
