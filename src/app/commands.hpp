#pragma once
// The hygear subcommands. Each returns the process exit code:
//   0 success, 1 unexpected failure (I/O), 2 bad input (InputError), 3 numerical failure.
#include <string>
#include <vector>

namespace hygear::app {

/// Command-line values that replace the case's analyses.transient settings (0 / empty = keep).
struct TransientOptions {
  double duration = 0, revolutions = 0, dt = 0;
  int steps_per_mesh_period = 0;
  std::string solver;
  /// PETSc options for the petsc solver ("-ksp_type cg ..."; every solving command takes them,
  /// kept here so that a sweep passes them on to its points); "" = none
  std::string petsc_options;
  std::string strategy;
  double skip = -1;           ///< start-up left out of the statistics [s]; < 0 = keep
  int vtk_stride = -1;        ///< VTK every n-th step (0 = none); < 0 = keep
  double sample_rate_hz = 0;  ///< time-series rate [Hz]; 0 = keep
};

/// `hygear sweep` only.
struct SweepOptions {
  std::vector<std::string> parameters;  ///< --param specs
  int jobs = 0;                         ///< parallel points; 0 = all cores
  bool retry_failed = false;            ///< re-run points that failed before
  bool restart = false;                 ///< discard a previous sweep in the output folder
  bool mpi = false;                     ///< --mpi: points handed out to the MPI ranks
  std::string slurm_script;             ///< --slurm FILE: write a job array, run nothing
  long point = -1;                      ///< --point INDEX: run that point alone; < 0 = all
  bool collect = false;                 ///< --collect: tables from the points' folders only
};

struct CommonOptions {
  std::string case_path;
  std::string out_dir;  ///< empty = results/<case name>
  std::vector<std::string> overrides;
  bool quiet = false;
  std::string analyses;  ///< run / sweep: "static,modal,transient" subset; empty = the case's
  TransientOptions transient;
  SweepOptions sweep;
  std::string speed_rpm;  ///< campbell: START:STOP:COUNT; empty = 0 to 1.25 x the case's speed
  /// ts-check: the largest relative difference accepted, TSALPHA2's own spectral radius (< 0:
  /// the case's integrator), TSALPHA2's own start-up instead of HyGear's a0.
  double ts_tolerance = 1e-8, ts_rho_inf = -1;
  bool ts_petsc_startup = false;
};

enum class Command { Check, Static, Modal, Transient, Run, Export, Sweep, Campbell, TsCheck };

int run_command(Command command, const CommonOptions& options);

/// The analyses `run` performs: the --analyses list, else the case's analyses block. Throws
/// InputError for an unknown name.
struct AnalysisChoice {
  bool statics = false, modal = false, transient = false;
};
AnalysisChoice parse_analyses(const std::string& list);

/// The command-line form of the transient options, for child processes.
std::vector<std::string> transient_arguments(const TransientOptions& options);

/// `hygear sweep` (app/sweep_command.cpp).
int run_sweep(const CommonOptions& options);

}  // namespace hygear::app
