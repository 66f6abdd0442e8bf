#include "app/commands.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analyses/bearing_linearisation.hpp"
#include "analyses/campbell.hpp"
#include "analyses/export_matrices.hpp"
#include "analyses/modal_analysis.hpp"
#include "analyses/model_summary.hpp"
#include "analyses/ring_reduction.hpp"
#include "analyses/static_analysis.hpp"
#include "analyses/transient_analysis.hpp"
#include "analyses/ts_check.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/text.hpp"
#include "io/case_reader.hpp"
#include "linsolve/sparse_solver.hpp"
#include "output/json_file.hpp"
#include "output/output_folder.hpp"
#include "parallel/mpi_session.hpp"

namespace hygear::app {

namespace fs = std::filesystem;

namespace {

// Creates the output folder and clears what an earlier run wrote there: summary.json is written
// last, so its presence means the run finished, and no older table can pass for this run's.
std::string prepare_output(const CommonOptions& opt, const std::string& default_dir) {
  const std::string dir = opt.out_dir.empty() ? "results/" + default_dir : opt.out_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create output folder " + dir + ": " + ec.message());
  output::clear_result_files(dir);
  return dir;
}

void print_static(const nlohmann::json& s) {
  if (!s.contains("load_sharing")) {
    std::printf("static: output torque %.6g N m\n", s["output_torque_Nm"].get<double>());
    return;
  }
  const auto& ls = s["load_sharing"];
  auto v = [](const nlohmann::json& x) { return x.is_null() ? NAN : x.get<double>(); };
  std::printf("static load sharing: sun-planet %.4f  ring-planet %.4f  system %.4f\n",
              v(ls["sun_planet"]), v(ls["ring_planet"]), v(ls["system"]));
  std::printf("  planet forces sun-planet [N]:");
  for (const auto& f : s["planet_forces_N"]["sun_planet"]) std::printf(" %.6g", f.get<double>());
  std::printf("\n  output torque %.6g N m (input %.6g N m)\n", s["output_torque_Nm"].get<double>(),
              s["input_torque_Nm"].get<double>());
  if (s.contains("revolution"))
    std::printf("  over %d carrier revolution(s) (%d steps): max system load sharing %.4f\n",
                s["revolution"]["revolutions"].get<int>(), s["revolution"]["steps"].get<int>(),
                v(s["revolution"]["load_sharing_max"]["system"]));
}

// The modes within 5 % of a mesh harmonic at the case's speed (modal and campbell).
void print_near_resonances(const nlohmann::json& list) {
  if (list.empty()) {
    std::printf("  no mode within 5 %% of a mesh harmonic (1st-3rd) at the case's speed\n");
    return;
  }
  std::printf("  modes within 5 %% of a mesh harmonic at the case's speed:\n");
  for (const auto& n : list)
    std::printf("    %10.2f Hz %-13s  %-28s %10.2f Hz  %+6.2f %%%s\n",
                n["frequency_hz"].get<double>(), n["type"].get<std::string>().c_str(),
                n["excitation"].get<std::string>().c_str(), n["excitation_hz"].get<double>(),
                n["separation_percent"].get<double>(),
                n["excitable"].get<bool>() ? "" : "  (suppressed by planet phasing)");
}

void print_modal(const nlohmann::json& m) {
  std::printf("modal (%s): %zu modes\n", m["method"].get<std::string>().c_str(),
              m["frequencies_hz"].size());
  int shown = 0;
  for (const auto& g : m["modes"]) {
    if (++shown > 14) {
      std::printf("  ... (see modal_frequencies.csv)\n");
      break;
    }
    std::printf("  %12.2f Hz  %-13s x%d", g["frequency_hz"].get<double>(),
                g["type"].get<std::string>().c_str(), g["multiplicity"].get<int>());
    if (g.contains("ring_strain_energy_share"))
      std::printf("  ring %5.1f %% of strain energy",
                  100 * g["ring_strain_energy_share"].get<double>());
    std::printf("\n");
  }
  if (m.contains("near_resonances")) print_near_resonances(m["near_resonances"]);
}

// Campbell diagram over the --speed-rpm range (default 0 to 1.25 x the case's speed), and the
// interference diagram of the planet stage at the case's speed.
CampbellResult run_campbell(const GearSystem& system, const ModalSettings& modal,
                            const std::string& range, const std::string& dir) {
  const Model& model = system.model();
  std::string text = range;
  if (text.empty()) {
    if (!model.loads.input || !(model.loads.input->speed_rpm > 0))
      throw InputError("command line", 0, "--speed-rpm",
                       "the case gives no input speed (loads.input.speed_rpm): give the range, "
                       "e.g. --speed-rpm 0:2000:201");
    char buf[64];
    std::snprintf(buf, sizeof buf, "0:%.12g:126", 1.25 * model.loads.input->speed_rpm);
    text = buf;
  }
  log::info("Campbell diagram ...");
  CampbellResult result =
      run_campbell_analysis(system, modal, parse_speed_range(text, "--speed-rpm"), dir);
  const nlohmann::json& j = result.campbell;
  std::printf("campbell: %d mode groups, %d orders, %zu crossings from %.6g to %.6g rpm\n",
              j["mode_groups"].get<int>(), j["orders"].get<int>(), j["crossings"].size(),
              j["speed_rpm"]["start"].get<double>(), j["speed_rpm"]["stop"].get<double>());
  if (j.contains("near_resonances")) print_near_resonances(j["near_resonances"]);
  if (const nlohmann::json& f = result.interference; !f.is_null()) {
    std::printf(
        "interference (%s, %d planets): %zu coincidences (a mode within 5 %% of a "
        "planet-mesh harmonic and not ruled out by phasing), %zu ruled out\n",
        f["stage"].get<std::string>().c_str(), f["planets"].get<int>(), f["coincidences"].size(),
        f["ruled_out"].size());
    for (const auto& c : f["coincidences"])
      std::printf("    %10.2f Hz %-13s  nodal diameter %-4s %-22s %+6.2f %%\n",
                  c["frequency_hz"].get<double>(), c["type"].get<std::string>().c_str(),
                  c["nodal_diameter"].is_null() ? "-" : c["nodal_diameter"].dump().c_str(),
                  c["order"].get<std::string>().c_str(), c["separation_percent"].get<double>());
  }
  return result;
}

void print_dynamic(const nlohmann::json& d) {
  auto v = [](const nlohmann::json& x) { return x.is_null() ? NAN : x.get<double>(); };
  std::printf("transient: %ld steps of %.4g s (%s, %s)%s\n", d["steps"].get<long>(),
              d["dt_s"].get<double>(), d["integrator"].get<std::string>().c_str(),
              d["solver"].get<std::string>().c_str(),
              d["interrupted"].get<bool>() ? "  INTERRUPTED" : "");
  if (!d["load_sharing"].is_null()) {
    const auto& ls = d["load_sharing"];
    std::printf(
        "  dynamic load sharing (mean / max over %d mesh periods): sun-planet %.4f / %.4f"
        "  ring-planet %.4f / %.4f  system %.4f / %.4f\n",
        ls["periods"].get<int>(), v(ls["sun_planet"]["mean"]), v(ls["sun_planet"]["max"]),
        v(ls["ring_planet"]["mean"]), v(ls["ring_planet"]["max"]), v(ls["system"]["mean"]),
        v(ls["system"]["max"]));
    const auto& in = ls["instantaneous"];
    std::printf(
        "  instantaneous load sharing N max F_i / sum F (mean / max over the run): sun-planet "
        "%.4f / %.4f  ring-planet %.4f / %.4f\n",
        v(in["sun_planet"]["mean"]), v(in["sun_planet"]["max"]), v(in["ring_planet"]["mean"]),
        v(in["ring_planet"]["max"]));
  }
  std::printf("  dynamic load factors (max / own static force):");
  for (const auto& [name, k] : d["dynamic_load_factor"].items())
    std::printf(" %s %.4f", printable(name).c_str(), v(k));
  std::printf("\n");
  if (d.contains("quasi_static") && d["quasi_static"].is_object()) {
    const auto& q = d["quasi_static"];
    if (q["load_sharing"].is_object()) {
      const auto& ql = q["load_sharing"];
      std::printf(
          "  quasi-static track (%ld samples, the same statistics): load sharing eq 26 mean / max "
          "%.4f / %.4f, instantaneous max %.4f\n",
          q["samples"].get<long>(), v(ql["system"]["mean"]), v(ql["system"]["max"]),
          v(ql["instantaneous"]["system"]["max"]));
    }
    std::printf("  dynamic factors over the quasi-static track (max F / max F_qs):");
    for (const auto& [name, k] : q["dynamic_factor"].items())
      std::printf(" %s %.4f", printable(name).c_str(), v(k));
    std::printf("\n");
  }
  if (!d.contains("design_factors")) return;
  const auto& df = d["design_factors"];
  std::printf("  ISO 6336-1 K_v (method B):   ");
  for (const auto& [name, k] : df["iso6336_1_kv_method_b"].items())
    if (!k.is_null()) std::printf(" %s %.4f", printable(name).c_str(), k.get<double>());
  if (!df["not_computed"].empty())
    std::printf("  (not for %zu meshes: see design_factors.not_computed)",
                df["not_computed"].size());
  std::printf("\n");
  if (!d["planet_mesh_load_factor"].empty()) {
    std::printf("  planet mesh load factors (max / stage-mean static force):");
    for (const auto& [name, k] : d["planet_mesh_load_factor"].items())
      std::printf(" %s %.4f", printable(name).c_str(), v(k));
    std::printf("\n");
  }
  for (const auto& [stage, k] : df["iec61400_4_k_gamma"].items())
    if (!k.is_null())
      std::printf("  IEC 61400-4 K_gamma (%s): %.2f  beside the dynamic load sharing above\n",
                  printable(stage).c_str(), k.get<double>());
}

// One screen: what was compared, the largest differences and the timings.
void print_ts_check(const nlohmann::json& j) {
  auto v = [](const nlohmann::json& x) { return x.is_null() ? NAN : x.get<double>(); };
  auto p = [](const nlohmann::json& x, const char* key) { return x[key].get<double>(); };
  const auto& hp = j["hygear_parameters"];
  const auto& pp = j["petsc_parameters"];
  std::string radius;
  if (!j["petsc_rho_inf"].is_null()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " with radius %.4g", j["petsc_rho_inf"].get<double>());
    radius = buf;
  }
  std::printf("ts-check: HyGear's %s (rho_inf %.4g) against PETSc's TSALPHA2%s\n",
              j["integrator"].get<std::string>().c_str(), p(j, "rho_inf"), radius.c_str());
  std::printf("  %ld steps of %.6g s (%.6g s), %d DOFs, solver %s, contact loss %s\n",
              j["steps"].get<long>(), p(j, "dt_s"), p(j, "duration_s"), j["dofs"].get<int>(),
              j["solver"].get<std::string>().c_str(), j["contact_loss"].get<bool>() ? "on" : "off");
  std::printf("  parameters   alpha_m    alpha_f    gamma      beta\n");
  std::printf("    HyGear     %-10.6f %-10.6f %-10.6f %-10.6f (alpha: weights of step n)\n",
              p(hp, "alpha_m"), p(hp, "alpha_f"), p(hp, "gamma"), p(hp, "beta"));
  std::printf("    TSALPHA2   %-10.6f %-10.6f %-10.6f %-10.6f (alpha: weights of step n+1)\n",
              p(pp, "alpha_m"), p(pp, "alpha_f"), p(pp, "gamma"), p(pp, "beta"));
  std::printf("  initial acceleration: %s\n",
              j["initial_acceleration"] == "petsc"
                  ? "TSALPHA2's own (backward differences of two backward-Euler half steps)"
                  : "HyGear's M a0 = -F(u0, v0, 0), given to TSALPHA2's start-up");
  const auto& at = j["max_difference_step"];
  std::printf("  largest relative difference (max-norm over the largest HyGear |x| so far):\n");
  std::printf("    u %.3e (step %ld)  v %.3e (step %ld)  a %.3e (step %ld)  tolerance %.3g\n",
              v(j["max_relative_difference_u"]), at["u"].get<long>(),
              v(j["max_relative_difference_v"]), at["v"].get<long>(),
              v(j["max_relative_difference_a"]), at["a"].get<long>(), p(j, "tolerance"));
  std::printf(
      "  time: HyGear %.3f s (%ld Newton iterations), TSALPHA2 %.3f s (%ld SNES iterations; "
      "PETSc's start and set-up %.3f s more)\n",
      p(j, "hygear_s"), j["hygear_newton_iterations"].get<long>(), p(j, "petsc_ts_s"),
      j["petsc_snes_iterations"].get<long>(), p(j, "petsc_setup_s"));
  std::printf("  %s\n", j["passed"].get<bool>() ? "agree within the tolerance" : "DIFFER");
}

// The case's transient settings with the command-line options applied; each value set on the
// command line is named by its option in later errors (e.g. a time grid with too many steps).
TransientSettings with_command_line(TransientSettings ts, const TransientOptions& to) {
  auto cli = [](const char* option) { return SettingOrigin{"command line", 0, option}; };
  if (to.duration > 0) ts.duration = to.duration, ts.duration_origin = cli("--duration");
  if (to.revolutions > 0) {
    ts.revolutions = to.revolutions, ts.duration = 0;
    ts.revolutions_origin = cli("--revolutions");
  }
  if (to.dt > 0) ts.dt = to.dt, ts.dt_origin = cli("--dt");
  if (to.steps_per_mesh_period > 0) {
    ts.steps_per_mesh_period = to.steps_per_mesh_period, ts.dt = 0;
    ts.steps_origin = cli("--steps-per-mesh-period");
  }
  if (!to.solver.empty()) ts.solver = to.solver;
  if (!to.strategy.empty()) ts.strategy = to.strategy;
  if (to.skip >= 0) ts.skip = to.skip, ts.skip_origin = cli("--skip");
  if (to.vtk_stride >= 0) ts.vtk_stride = to.vtk_stride;
  if (to.sample_rate_hz > 0) ts.sample_rate_hz = to.sample_rate_hz;
  return ts;
}

int execute(Command command, const CommonOptions& opt) {
  log::set_quiet(opt.quiet);
  if (command == Command::TsCheck) require_ts_check_build();   // before any output folder
  if (command != Command::Check) install_interrupt_handler();  // SIGINT, SIGTERM, SIGHUP
  if (!opt.out_dir.empty() && command != Command::Check) {
    std::error_code ec;  // a stale summary must not outlive a run that fails while reading
    fs::remove(fs::path(opt.out_dir) / "summary.json", ec);
  }
  io::Case c = io::read_case(opt.case_path, opt.overrides);
  nlohmann::json linearised;  // load-dependent bearings at their static load
  c.model = linearise_bearings(std::move(c.model), c.analyses.statics, &linearised);
  GearSystem system(std::move(c.model));
  const Model& model = system.model();

  if (command == Command::Check) {
    std::cout << model_summary_text(system);
    std::cout << "\ncase OK: " << c.file << "\n";
    return 0;
  }
  const std::string dir =
      prepare_output(opt, model.name + (command == Command::Campbell  ? "-campbell"
                                        : command == Command::TsCheck ? "-ts-check"
                                                                      : ""));
  nlohmann::json summary = {{"case", model.name},
                            {"case_file", c.file},
                            {"overrides", opt.overrides},
                            {"hygear_version", HYGEAR_VERSION},
                            {"model", model_summary_json(system)}};
  if (!linearised.is_null()) summary["bearing_linearisation"] = linearised;
  if (const nlohmann::json red = ring_reduction_report(system); !red.is_null()) {
    summary["ring_reduction"] = red;
    std::printf(
        "reduced ring: %d modes (up to %.1f Hz); against the unreduced model the coupled modes "
        "below %.1f Hz are within %.3g, within 0.05 %% below %.1f Hz\n",
        red["retained_modes"].get<int>(), red["highest_retained_ring_mode_hz"].get<double>(),
        red["frequency_limit_hz"].get<double>(), red["max_frequency_error"].get<double>(),
        red["within_0.05_percent_below_hz"].get<double>());
  }
  if (command == Command::Export) {
    summary["export"] = export_matrices(system, dir);
    output::write_json_atomic(dir + "/summary.json", summary);
    std::printf("exported M, C, K and %zu mesh couplings to %s\n", model.meshes.size(),
                dir.c_str());
    return 0;
  }
  if (command == Command::Campbell) {
    CampbellResult r = run_campbell(system, c.analyses.modal, opt.speed_rpm, dir);
    summary["campbell"] = std::move(r.campbell);
    if (!r.interference.is_null()) summary["interference"] = std::move(r.interference);
    summary["interrupted"] = false;
    output::write_json_atomic(dir + "/summary.json", summary);
    std::printf("results in %s (summary.json, campbell.csv, campbell_crossings.csv%s)\n",
                dir.c_str(), summary.contains("interference") ? ", interference.csv" : "");
    return 0;
  }
  if (command == Command::TsCheck) {
    TransientSettings ts = with_command_line(c.analyses.transient, opt.transient);
    ts.skip = 0;  // no statistics: the case's start-up share does not apply
    TsCheckOptions tc;
    tc.tolerance = opt.ts_tolerance;
    tc.petsc_rho_inf = opt.ts_rho_inf;
    tc.petsc_startup = opt.ts_petsc_startup;
    log::info("ts-check ...");
    TsCheckResult r = run_ts_check(system, ts, tc, dir);
    print_ts_check(r.summary);
    // summary.json means a passed check; ts_check.csv shows where a failed one differs.
    if (!r.failure.empty())
      throw NumericalError(r.failure + " (per step: " + dir + "/ts_check.csv)");
    summary["ts_check"] = std::move(r.summary);
    summary["interrupted"] = false;
    output::write_json_atomic(dir + "/summary.json", summary);
    std::printf("results in %s (summary.json, ts_check.csv)\n", dir.c_str());
    return 0;
  }
  AnalysisChoice run{c.analyses.statics.requested, c.analyses.modal.requested,
                     c.analyses.transient.requested};
  if (!opt.analyses.empty()) run = parse_analyses(opt.analyses);
  const bool is_run = command == Command::Run;
  bool want_static = command == Command::Static || (is_run && run.statics);
  bool want_modal = command == Command::Modal || (is_run && run.modal);
  bool want_transient = command == Command::Transient || (is_run && run.transient);
  if (is_run && !want_static && !want_modal && !want_transient)
    throw InputError(c.file, 0, "analyses",
                     "the case asks for no analysis; add e.g. 'analyses: {static: {}, modal: {}}'");
  // A stop request between analyses skips the rest; the transient polls it at every step.
  if (want_static && !interrupted()) {
    log::info("static load sharing ...");
    summary["static"] = run_static_analysis(system, c.analyses.statics, dir);
    print_static(summary["static"]);
  }
  if (want_modal && !interrupted()) {
    log::info("modal analysis ...");
    summary["modal"] = run_modal_analysis(system, c.analyses.modal, dir);
    print_modal(summary["modal"]);
  }
  if (want_transient && !interrupted()) {
    const TransientSettings ts = with_command_line(c.analyses.transient, opt.transient);
    log::info("transient analysis ...");
    summary["dynamic"] = run_transient_analysis(system, ts, dir);
    print_dynamic(summary["dynamic"]);
  }
  summary["interrupted"] = interrupted();
  output::write_json_atomic(dir + "/summary.json", summary);
  if (interrupted()) {
    log::warn("stopped by signal " + std::to_string(interrupt_signal()) +
              " before every analysis finished (\"interrupted\": true in summary.json)");
    std::printf("results so far in %s (summary.json, INTERRUPTED)\n", dir.c_str());
    return interrupted_exit_code();
  }
  std::printf("results in %s (summary.json)\n", dir.c_str());
  return 0;
}

}  // namespace

AnalysisChoice parse_analyses(const std::string& list) {
  AnalysisChoice a;
  std::string word;
  auto take = [&] {
    if (word == "static")
      a.statics = true;
    else if (word == "modal")
      a.modal = true;
    else if (word == "transient")
      a.transient = true;
    else
      throw InputError("command line", 0, "--analyses",
                       "unknown analysis '" + word + "' (static, modal, transient)");
    word.clear();
  };
  for (char ch : list) {
    if (ch == ',')
      take();
    else if (ch != ' ')
      word += ch;
  }
  take();
  return a;
}

std::vector<std::string> transient_arguments(const TransientOptions& to) {
  std::vector<std::string> a;
  auto number = [&](const char* flag, double v) {
    if (v <= 0) return;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    a.insert(a.end(), {flag, buf});
  };
  number("--duration", to.duration);
  number("--revolutions", to.revolutions);
  number("--dt", to.dt);
  number("--sample-rate", to.sample_rate_hz);
  if (to.steps_per_mesh_period > 0)
    a.insert(a.end(), {"--steps-per-mesh-period", std::to_string(to.steps_per_mesh_period)});
  if (to.skip >= 0) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", to.skip);
    a.insert(a.end(), {"--skip", buf});
  }
  if (to.vtk_stride >= 0) a.insert(a.end(), {"--vtk-stride", std::to_string(to.vtk_stride)});
  if (!to.solver.empty()) a.insert(a.end(), {"--solver", to.solver});
  if (!to.petsc_options.empty()) a.insert(a.end(), {"--petsc-options", to.petsc_options});
  if (!to.strategy.empty()) a.insert(a.end(), {"--strategy", to.strategy});
  return a;
}

int run_command(Command command, const CommonOptions& opt) {
  try {
    if (!opt.transient.petsc_options.empty() && command != Command::Sweep)
      try {  // sweeps pass them on to their points
        linsolve::set_petsc_options(opt.transient.petsc_options);
      } catch (const std::invalid_argument& e) {
        throw InputError("command line", 0, "--petsc-options", e.what());
      }
    // One run on several ranks: rank 0 runs the command and the others serve its petsc
    // solvers' solves until it finishes (doc/petsc.md).
    const bool several_ranks = command != Command::Sweep && parallel::launched_size() > 1;
    if (several_ranks) try {
        if (linsolve::serve_shared_solves()) return 0;
      } catch (const std::invalid_argument& e) {
        throw InputError("command line", 0, "mpirun -np", e.what());
      }
    if (several_ranks) {
      const int code = execute(command, opt);
      if (linsolve::shared_solver_count() == 0)
        std::cerr << "note: " << parallel::size()
                  << " MPI ranks, but no linear solve used PETSc, so rank 0 did all the work; "
                     "shared solves need the petsc solver (`--solver petsc` for transient and "
                     "run, `solver: petsc` in analyses.static or analyses.modal)\n";
      return code;
    }
    if (command == Command::Sweep) return run_sweep(opt);
    return execute(command, opt);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const NumericalError& e) {
    std::cerr << "numerical error: " << e.what() << '\n';
    return 3;
  } catch (const OutputError& e) {
    std::cerr << "output error: " << e.what() << '\n';
    return 5;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace hygear::app
