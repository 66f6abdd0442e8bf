#pragma once
// What the case asks each analysis to do (the "analyses:" block of a case file).
#include <string>

namespace hygear {

/// Where a setting's value came from, for errors found after reading (e.g. a time grid with too
/// many steps): a case key at file:line, or a command-line option (file "command line").
struct SettingOrigin {
  std::string file;
  int line = 0;
  std::string key;
};

struct StaticSettings {
  bool requested = false;
  double carrier_angle = 0;   ///< configuration of the reported equilibrium [rad]
  int revolution_steps = 72;  ///< carrier positions per revolution (0 = no trajectory)
  int revolutions = 1;        ///< carrier revolutions of the trajectory (runouts may need several)
  bool contact_loss = true;   ///< meshes may separate (never pull)
  std::string solver = "cholmod";
};

struct ModalSettings {
  /// method auto solves densely up to this many DOFs, by shift-invert above (by slepc above
  /// when the solver is petsc and SLEPc is in the build).
  static constexpr int kDenseLimit = 1500;

  bool requested = false;
  int count = 0;                ///< modes wanted; 0 = all (dense) / 20 (shift-invert, slepc)
  std::string method = "auto";  ///< auto | dense | shift-invert | slepc
  std::string solver = "cholmod";

  bool dense(int dofs) const {
    return method == "dense" || (method == "auto" && dofs <= kDenseLimit);
  }
  /// Most modes the method computes for a model with dofs DOFs: all of them (dense), or one
  /// fewer (shift-invert, slepc: Lanczos and Krylov-Schur need fewer modes than DOFs).
  int max_count(int dofs) const { return dense(dofs) ? dofs : dofs - 1; }
};

struct TransientSettings {
  bool requested = false;
  double duration = 0;                 ///< [s]; 0 = from revolutions
  double revolutions = 1;              ///< carrier revolutions (first stage) when duration is 0
  double dt = 0;                       ///< [s]; 0 = from steps_per_mesh_period
  int steps_per_mesh_period = 32;      ///< of the fastest mesh
  std::string integrator = "newmark";  ///< newmark | hht | generalized-alpha
  double rho_inf = 0.9;  ///< spectral radius at infinite step (hht, generalized-alpha)
  std::string solver = "cholmod";
  std::string strategy = "auto";  ///< auto | dense | refactor | low-rank (doc/performance.md)
  bool contact_loss = true;
  std::string initial = "static";  ///< static | rest | sun-position
  double sun_x = 0, sun_y = 0;     ///< sun-position initial condition [m]
  double skip = 0;                 ///< start-up time left out of the statistics [s]
  int output_stride = 1;           ///< write every n-th step to the time-series CSV
  /// Time-series rate [Hz] (0 = every output_stride-th step): dt is shortened to divide
  /// 1 / sample_rate_hz and the series is written every (1 / sample_rate_hz) / dt steps.
  double sample_rate_hz = 0;
  /// The quasi-static track of the run (QuasiStaticTrack): auto (up to 2000 DOFs) | on | off.
  std::string quasi_static = "auto";
  int vtk_stride = 0;      ///< write every n-th step to VTK (0 = no VTK)
  double vtk_scale = 1.0;  ///< displacement magnification in the VTK geometry
  /// Origins of the values that set the time grid (case keys or command-line options).
  SettingOrigin duration_origin, revolutions_origin, dt_origin, steps_origin, skip_origin;
};

struct AnalysisSettings {
  StaticSettings statics;
  ModalSettings modal;
  TransientSettings transient;
};

}  // namespace hygear
