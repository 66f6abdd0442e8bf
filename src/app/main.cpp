// hygear: command-line front end. See `hygear --help` and README.md.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "core/text.hpp"
#include "linsolve/sparse_solver.hpp"
#include "parallel/mpi_session.hpp"

int main(int argc, char** argv) {
  using hygear::app::Command;
  CLI::App app{
      "HyGear " HYGEAR_VERSION
      ": dynamics of wind-turbine gearboxes (lumped planetary + parallel helical stages).\n"
      "Cases are YAML files in SI units (doc/case-format.md)."};
  app.set_version_flag("--version", HYGEAR_VERSION);
  app.require_subcommand(1);

  hygear::app::CommonOptions opt;
  std::string ring;
  Command command = Command::Check;
  auto add = [&](const char* name, const char* help, Command cmd, bool writes) {
    CLI::App* sub = app.add_subcommand(name, help);
    sub->add_option("CASE", opt.case_path, "case file, or a folder holding case.yaml")->required();
    sub->add_option("--set", opt.overrides,
                    "override a case value: dotted.key=value (repeatable); list items by name or "
                    "index, e.g. --set bodies.sun.mass=120");
    sub->add_option("--ring", ring,
                    "ring gear model: rigid, or fe (the case's flexible_rings entry); the same as "
                    "--set model.ring=...")
        ->check(CLI::IsMember({"rigid", "fe"}));
    sub->add_flag("-q,--quiet", opt.quiet, "no progress messages on stderr");
    if (writes)
      sub->add_option(
          "-o,--output", opt.out_dir,
          cmd == Command::Sweep      ? "output folder (default results/<case name>-sweep)"
          : cmd == Command::Campbell ? "output folder (default results/<case name>-campbell)"
          : cmd == Command::TsCheck  ? "output folder (default results/<case name>-ts-check)"
                                     : "output folder (default results/<case name>)");
    if (writes && cmd != Command::Export)  // every command that solves
      sub->add_option("--petsc-options", opt.transient.petsc_options,
                      "PETSc options for the petsc solver (--solver petsc, or a case's "
                      "solver: petsc), quoted as one word, e.g. '-ksp_type cg -pc_type gamg' "
                      "or '-log_view' (added to PETSC_OPTIONS; default: MUMPS LU)");
    sub->callback([&command, cmd] { command = cmd; });
    return sub;
  };
  add("check", "validate a case and print the model summary (bodies, DOFs, meshes, bearings)",
      Command::Check, false);
  add("static", "static load sharing (Kahraman's static model) and the sun-centre trajectory",
      Command::Static, true);
  add("modal", "natural frequencies, mode shapes and types, modal strain energy", Command::Modal,
      true);
  // CLI11's PositiveNumber lets nan and inf through: a time span or step must be a number.
  auto finite_number = [](bool zero_allowed) {
    return CLI::Validator(
        [zero_allowed](std::string& text) -> std::string {
          double v = 0;
          std::size_t used = 0;
          try {
            v = std::stod(text, &used);
          } catch (const std::exception&) {
            used = 0;
          }
          if (used != text.size() || !std::isfinite(v) || v < 0 || (v == 0 && !zero_allowed))
            return std::string("must be a finite ") + (zero_allowed ? "non-negative" : "positive") +
                   " number, got '" + text + "'";
          return {};
        },
        zero_allowed ? "NON-NEGATIVE" : "POSITIVE");
  };
  const CLI::Validator finite_positive = finite_number(false);
  const CLI::Validator finite_non_negative = finite_number(true);
  // The transient's time span, step and solver: for transient, run and sweep.
  auto add_transient_options = [&opt, &finite_positive, &finite_non_negative](CLI::App* sub) {
    CLI::Option* duration =
        sub->add_option("--duration", opt.transient.duration, "simulated time [s]")
            ->check(finite_positive);
    sub->add_option("--revolutions", opt.transient.revolutions, "simulated carrier revolutions")
        ->check(finite_positive)
        ->excludes(duration);
    CLI::Option* dt =
        sub->add_option("--dt", opt.transient.dt, "time step [s]")->check(finite_positive);
    sub->add_option("--steps-per-mesh-period", opt.transient.steps_per_mesh_period,
                    "time steps per period of the fastest mesh (default 32)")
        ->check(CLI::Range(4, 100000))
        ->excludes(dt);
    sub->add_option("--solver", opt.transient.solver, "sparse solver")
        ->check(CLI::IsMember(hygear::linsolve::solver_names()));
    sub->add_option("--strategy", opt.transient.strategy,
                    "Newton matrix: auto (default: dense up to 200 DOFs, low-rank above), dense, "
                    "refactor (sparse, every step) or low-rank (constant part factored once, "
                    "meshes by a Woodbury update); doc/performance.md")
        ->check(CLI::IsMember({"auto", "dense", "refactor", "low-rank"}));
    sub->add_option("--skip", opt.transient.skip,
                    "start-up time left out of the statistics [s] (the case's "
                    "analyses.transient.skip)")
        ->check(finite_non_negative);
    sub->add_option("--sample-rate", opt.transient.sample_rate_hz,
                    "write the time series at this rate [Hz] (the step is shortened to divide "
                    "its interval; the case's analyses.transient.sample_rate_hz)")
        ->check(finite_positive);
    sub->add_option("--vtk-stride", opt.transient.vtk_stride,
                    "write every n-th step to VTK for ParaView, 0 = none (the case's "
                    "analyses.transient.vtk.stride)")
        ->check(CLI::Range(0, 1000000));
  };
  add_transient_options(
      add("transient", "time integration: dynamic load sharing, dynamic load factors, VTK output",
          Command::Transient, true));
  auto add_analyses = [&opt](CLI::App* sub) {
    sub->add_option("--analyses", opt.analyses,
                    "comma list of static, modal, transient (default: the case's analyses block)");
  };
  CLI::App* run =
      add("run", "every analysis the case's 'analyses' block asks for", Command::Run, true);
  add_analyses(run);
  add_transient_options(run);
  CLI::App* sweep =
      add("sweep", "run the case over a grid of parameter values, in parallel; resumable",
          Command::Sweep, true);
  sweep
      ->add_option("--param", opt.sweep.parameters,
                   "swept case value: dotted.key=start:stop:count (both ends included) or "
                   "dotted.key=v1,v2,...; repeat for a grid (first varies slowest)")
      ->required();
  sweep->add_option("-j,--jobs", opt.sweep.jobs, "points run at a time (default: all cores)")
      ->check(CLI::Range(1, 1024));
  sweep->add_flag("--retry-failed", opt.sweep.retry_failed,
                  "on resume, run the points that failed before again");
  sweep->add_flag("--restart", opt.sweep.restart,
                  "discard a previous sweep in the output folder and start over");
  // Distributed sweeps (doc/sweeps.md): the output folder is shared by every process.
  sweep->add_flag("--mpi", opt.sweep.mpi,
                  "under mpirun -np K: rank 0 hands the points out, one at a time to each rank "
                  "(itself too), and writes the tables; -o must be on a filesystem every rank "
                  "sees. Not with -j");
  sweep
      ->add_option("--slurm", opt.sweep.slurm_script,
                   "write a Slurm batch script FILE (a job array, one --point task per pending "
                   "point) and the plan, run nothing, and print the --collect command; -o must "
                   "be on a filesystem every node sees")
      ->type_name("FILE");
  sweep
      ->add_option("--point", opt.sweep.point,
                   "run only the point of this index (0-based; a Slurm array task) into its "
                   "folder, unless it is done already; no tables")
      ->type_name("INDEX")
      ->check(CLI::NonNegativeNumber);
  sweep->add_flag("--collect", opt.sweep.collect,
                  "run nothing: write sweep.csv and summary.json from the points' folders "
                  "(points without a complete summary.json are pending)");
  add_analyses(sweep);
  add_transient_options(sweep);
  add("export", "write M, C, K and mesh coupling vectors in Matrix Market form", Command::Export,
      true);
  CLI::App* campbell = add("campbell",
                           "Campbell diagram: natural frequencies against input speed with the "
                           "mesh and shaft orders, and their crossings (doc/campbell.md)",
                           Command::Campbell, true);
  campbell->add_option("--speed-rpm", opt.speed_rpm,
                       "input speeds START:STOP:COUNT [rpm], both ends included (default "
                       "0 to 1.25 x the case's speed, 126 points)");
  CLI::App* ts_check =
      add("ts-check",
          "cross-check of HyGear's time integrator against PETSc's TSALPHA2 on the transient's "
          "model: N steps of dt each, per-step differences of u, v, a (PETSc builds; "
          "doc/petsc.md)",
          Command::TsCheck, true);
  add_transient_options(ts_check);
  ts_check
      ->add_option("--tolerance", opt.ts_tolerance,
                   "largest relative difference of u, v and a accepted (default 1e-8); above it "
                   "exit 3 naming the step")
      ->check(finite_positive);
  ts_check
      ->add_option("--ts-rho-inf", opt.ts_rho_inf,
                   "give TSALPHA2 this spectral radius (TSAlpha2SetRadius) instead of the case's "
                   "integrator (to see the check fail); the same as -ts_alpha_radius")
      ->check(CLI::Range(0.0, 1.0));
  ts_check->add_flag("--ts-petsc-startup", opt.ts_petsc_startup,
                     "let TSALPHA2 estimate the initial acceleration itself (two backward-Euler "
                     "half steps) instead of starting from HyGear's consistent a0");
  // An unknown first word is named (CLI11 would only say that a subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    const std::string word = argv[1];
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      const std::string near = hygear::closest_word(word, names);
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      std::fprintf(stderr,
                   "error: unknown subcommand '%s'%s; the subcommands are %s (hygear --help)\n",
                   hygear::printable(word).c_str(),
                   near.empty() ? "" : ("; did you mean '" + near + "'?").c_str(), list.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!ring.empty()) opt.overrides.push_back("model.ring=" + ring);
  const int code = hygear::app::run_command(command, opt);
  hygear::parallel::finish_mpi();  // PETSc and MPI, when a command started them
  return code;
}
