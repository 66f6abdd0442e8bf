#include "analyses/transient_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "analyses/design_factors.hpp"
#include "analyses/dynamic_statistics.hpp"
#include "analyses/gear_operator.hpp"
#include "analyses/load_sharing.hpp"
#include "analyses/quasi_static_track.hpp"
#include "analyses/ring_results.hpp"
#include "analyses/static_analysis.hpp"
#include "analyses/transient_scene.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "integrators/generalized_alpha.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"

namespace hygear {

namespace {

/// The largest number of time steps a run may take (about 10 h at 1.5 us per step, and the
/// outputs of so many steps would fill a disk).
constexpr double kMaxSteps = 5e7;
/// A step longer than this share of the fastest mesh period does not resolve the mesh.
constexpr double kMaxStepPerMeshPeriod = 0.2;
/// A mesh out of contact for more than this share of the run is warned about.
constexpr double kLargeSeparatedShare = 0.05;

// The origin to name, or the case key `analyses.transient.<key>` when nothing was written.
SettingOrigin origin_or_key(const SettingOrigin& o, const Model& model, const char* key) {
  if (!o.key.empty()) return o;
  return {model.source_file, 0, std::string("analyses.transient.") + key};
}

// A time grid of more than kMaxSteps steps (or an overflowing one: 1e300 s, 1e-300 s) is an
// input error naming the value that made it so: the time step when the span would be fine at
// the default resolution, otherwise the span.
[[noreturn]] void too_many_steps(const Model& model, const TransientSettings& s, const TimeGrid& g,
                                 double steps, double default_dt) {
  const bool blame_step = !(g.duration / default_dt > kMaxSteps);
  SettingOrigin o =
      blame_step ? (s.dt > 0 ? origin_or_key(s.dt_origin, model, "dt")
                             : origin_or_key(s.steps_origin, model, "steps_per_mesh_period"))
                 : (s.duration > 0 ? origin_or_key(s.duration_origin, model, "duration")
                                   : origin_or_key(s.revolutions_origin, model, "revolutions"));
  std::ostringstream msg;
  msg.precision(6);
  msg << "the run would take " << steps << " time steps (" << g.duration << " s in steps of "
      << g.dt << " s); at most " << kMaxSteps << " steps are allowed: "
      << (blame_step ? "enlarge the time step" : "shorten the simulated time");
  throw InputError(o.file, o.line, o.key, msg.str());
}

TimeGrid time_grid(const GearSystem& system, const GearOperator& op, const TransientSettings& s) {
  const Model& model = system.model();
  TimeGrid g;
  double fastest = 0;
  // A run-up resolves the mesh at its top speed.
  const double top = op.speed().omega0 > 0 ? op.speed().top_speed() / op.speed().omega0 : 1.0;
  for (const MeshExcitation& x : op.excitations()) fastest = std::max(fastest, x.frequency * top);
  if (fastest > 0) g.fastest_mesh_period = 2 * kPi / fastest;
  g.dt = s.dt;
  if (g.dt <= 0) {
    if (!(fastest > 0))
      throw InputError(model.source_file, 0, "analyses.transient.dt",
                       "give dt: no mesh has tooth counts to derive the mesh period from");
    g.dt = g.fastest_mesh_period / s.steps_per_mesh_period;
  }
  g.output_stride = s.output_stride;
  if (s.sample_rate_hz > 0) {  // the step divides the sampling interval exactly
    const double interval = 1 / s.sample_rate_hz;
    const double k = std::ceil(interval / g.dt * (1 - 1e-12));
    if (!(k <= 1e6))
      throw InputError(model.source_file, 0, "analyses.transient.sample_rate_hz",
                       "the sampling interval is more than 1e6 time steps: raise sample_rate_hz");
    g.output_stride = static_cast<int>(k);
    g.dt = interval / k;
  }
  g.duration = s.duration;
  if (g.duration <= 0) {
    const double w_in = model.loads.input->speed_rpm * 2 * kPi / 60;
    const int c = model.stages.empty() ? -1 : system.rotation_dof(model.stages[0].carrier);
    const double wc = c >= 0 ? std::abs(system.kinematics()(c)) * w_in : 0.0;
    if (!(wc > 0))
      throw InputError(model.source_file, 0, "analyses.transient.duration",
                       "give duration: there is no carrier to count revolutions of");
    g.duration = s.revolutions * 2 * kPi / wc;
  }
  const double steps = std::ceil(g.duration / g.dt - 1e-9);
  if (!(steps <= kMaxSteps))  // also inf and NaN: the cast below would be undefined
    too_many_steps(model, s, g, steps, fastest > 0 ? g.fastest_mesh_period / 32 : g.dt);
  if (s.skip >= g.duration) {
    const SettingOrigin o = origin_or_key(s.skip_origin, model, "skip");
    const bool span_on_command_line =
        s.duration_origin.file == "command line" || s.revolutions_origin.file == "command line";
    std::ostringstream msg;
    msg << "the start-up time left out of the statistics (" << s.skip
        << " s) must be shorter than the simulated time (" << g.duration << " s); ";
    if (span_on_command_line && o.file != "command line")
      msg << "the case's skip is for its own run length: add --skip 0 (or any value below "
          << g.duration << " s) to the command line, or simulate longer";
    else
      msg << "shorten skip or lengthen the run";
    throw InputError(o.file, o.line, o.key, msg.str());
  }
  g.steps = static_cast<long>(steps);
  return g;
}

Vec initial_displacement(const GearSystem& system, const GearOperator& op,
                         const TransientSettings& s, StaticState* static_state) {
  const int n = system.dofs().size();
  StaticSettings st;
  st.contact_loss = s.contact_loss;
  st.solver = s.solver;
  *static_state = solve_static(system, op.configuration(0), op.body_rotations(0), st);
  if (s.initial == "rest") return Vec::Zero(n);
  Vec q = static_state->q;
  if (s.initial == "sun-position") {
    if (system.model().stages.empty())
      throw InputError(system.model().source_file, 0, "analyses.transient.initial",
                       "sun-position needs a planetary stage");
    const int sun = system.model().stages[0].sun;
    const int ix = system.dofs().index(sun, Axis::X), iy = system.dofs().index(sun, Axis::Y);
    if (ix < 0 || iy < 0)
      throw InputError(system.model().source_file, 0, "analyses.transient.initial",
                       "sun-position needs a DOF set with translations");
    q(ix) = s.sun_x, q(iy) = s.sun_y;
  }
  return q;
}

std::string largest_motion(const DofMap& dofs, const Vec& u) {
  int worst = 0;
  for (int i = 0; i < u.size(); ++i) {
    if (!std::isfinite(u(i))) return dofs.label(i) + " (not finite)";
    if (std::abs(u(i)) > std::abs(u(worst))) worst = i;
  }
  std::ostringstream o;
  o << dofs.label(worst) << " = " << u(worst);
  return o.str();
}

// Failures before the loop name their phase: the first step has not started.
NumericalError before_step_1(const char* phase, const NumericalError& e) {
  return NumericalError(std::string("transient: ") + phase +
                        " (t = 0 s, before step 1): " + e.what());
}

}  // namespace

GearOperatorOptions transient_operator_options(const TransientSettings& s) {
  return {s.contact_loss, s.solver, s.strategy};
}

TransientStart start_transient(const GearSystem& system, const TransientSettings& s) {
  const Model& model = system.model();
  if (!model.loads.input || !model.loads.output)
    throw InputError(model.source_file, 0, "loads",
                     "the transient analysis needs loads.input (body, torque, speed_rpm) and "
                     "loads.output (body)");
  TransientStart start;
  start.op = std::make_unique<GearOperator>(system, transient_operator_options(s));
  start.grid = time_grid(system, *start.op, s);
  try {
    start.u0 = initial_displacement(system, *start.op, s, &start.static_state);
  } catch (const NumericalError& e) {
    throw before_step_1("the initial state, a static equilibrium", e);
  }
  start.parameters = IntegratorParameters::from_name(s.integrator, s.rho_inf);
  start.newton.linear = !s.contact_loss;
  return start;
}

nlohmann::json run_transient_analysis(const GearSystem& system, const TransientSettings& s,
                                      const std::string& out_dir) {
  const Model& model = system.model();
  TransientStart start = start_transient(system, s);
  GearOperator& op = *start.op;
  const TimeGrid& grid = start.grid;
  const StaticState& st = start.static_state;
  const Vec& u0 = start.u0;
  const DofMap& dofs = system.dofs();
  const int n = dofs.size();
  const std::size_t nm = model.meshes.size();

  // Static mesh forces for the dynamic load factors (eq 28): each mesh's own, so that a planet
  // mesh's factor is dynamic only; the planet meshes' mesh load factor divides by their type's
  // mean instead (dynamics and load sharing together, as the paper's eq 28 did for them).
  const std::vector<double> f_static = st.mesh_force;
  std::vector<double> f_stage_mean(nm, NAN);
  for (const PlanetaryStage& stage : model.stages)
    for (const std::vector<int>* list : {&stage.sun_meshes, &stage.ring_meshes}) {
      double sum = 0;
      for (int m : *list) sum += st.mesh_force[m];
      for (int m : *list) f_stage_mean[m] = sum / list->size();
    }

  GeneralizedAlpha integ(start.parameters, start.newton);
  try {
    integ.initialize(op, 0.0, u0, Vec::Zero(n));
  } catch (const NumericalError& e) {
    throw before_step_1("the initial acceleration", e);
  }

  // Outputs.
  std::vector<std::string> header = {"time_s"};
  for (const GearMesh& m : model.meshes) header.push_back("F_" + m.name + "_N");
  for (const GearMesh& m : model.meshes) header.push_back("Kv_" + m.name);
  for (const GearMesh& m : model.meshes) header.push_back("dte_" + m.name + "_m");
  for (const Bearing& b : model.bearings) header.push_back("Fr_" + b.name + "_N");
  for (const Bearing& b : model.bearings) header.push_back("Fa_" + b.name + "_N");
  int sun_x = -1, sun_y = -1;
  if (!model.stages.empty()) {
    sun_x = dofs.index(model.stages[0].sun, Axis::X),
    sun_y = dofs.index(model.stages[0].sun, Axis::Y);
    if (sun_x >= 0) header.insert(header.end(), {"sun_x_m", "sun_y_m"});
  }
  const bool ramped = op.speed().ramped();
  if (ramped) header.push_back("input_speed_rpm");
  std::unique_ptr<QuasiStaticTrack> quasi;
  if (QuasiStaticTrack::wanted(s, n)) {
    quasi = std::make_unique<QuasiStaticTrack>(system, op, s);
    for (const GearMesh& m : model.meshes) header.push_back("Fqs_" + m.name + "_N");
  }
  output::CsvWriter series(out_dir + "/transient_time_series.csv", header);
  std::unique_ptr<TransientScene> vtk;
  if (s.vtk_stride > 0) vtk = std::make_unique<TransientScene>(system, s, out_dir);

  std::vector<PeriodMaxima> periods;
  for (std::size_t k = 0; k < model.stages.size(); ++k) {
    const double w = op.excitations()[model.stages[k].sun_meshes[0]].frequency;
    // Periods in nominal time (= t at constant speed): in a run-up they stay mesh periods.
    periods.emplace_back(static_cast<int>(nm), w > 0 ? 2 * kPi / w : 0.0,
                         op.speed().nominal_time(s.skip));
  }
  std::vector<InstantaneousSharing> instant;  // first stage: sun-planet, ring-planet
  if (!model.stages.empty())
    for (const std::vector<int>* list : {&model.stages[0].sun_meshes, &model.stages[0].ring_meshes})
      instant.emplace_back(*list, s.skip);
  std::vector<double> force_max(nm, -INFINITY);
  // FE rings: the largest stress (beam: fibre; plane stress: von Mises) and radial deflection
  // after skip, at the output stride.
  const std::size_t nr = model.flexible_rings.size();
  std::vector<double> ring_stress_max(nr, 0.0), ring_deflection_max(nr, 0.0);
  std::vector<RingPeakMonitor> ring_monitors;
  for (std::size_t r = 0; r < nr; ++r) ring_monitors.emplace_back(system, static_cast<int>(r));
  std::vector<long> separated_steps(nm, 0);  // recorded instants with the mesh out of contact
  long recorded_steps = 0;

  // Recorded quantities come from the operator's cached terms at t; buffers are reused.
  MeshState ms;
  GearOperator::BearingForces bf;
  std::vector<double> row;
  row.reserve(header.size());
  auto record = [&](long step, double t) {
    op.mesh_state(t, integ.u(), integ.v(), ms);
    for (std::size_t m = 0; m < nm; ++m)
      if (!std::isfinite(ms.force[m]))
        throw NumericalError("force of mesh " + model.meshes[m].name + " is not finite");
    for (PeriodMaxima& p : periods) p.add(op.speed().nominal_time(t), ms.force);
    for (InstantaneousSharing& x : instant) x.add(t, ms.force);
    ++recorded_steps;
    for (std::size_t m = 0; m < nm; ++m) separated_steps[m] += !ms.in_contact[m];
    if (t >= s.skip)
      for (std::size_t m = 0; m < nm; ++m) force_max[m] = std::max(force_max[m], ms.force[m]);
    if (step % grid.output_stride == 0 && t >= s.skip)
      for (std::size_t r = 0; r < nr; ++r) {
        const RingPeaks pk = ring_monitors[r].peaks(integ.u());
        ring_stress_max[r] = std::max(ring_stress_max[r], pk.stress);
        ring_deflection_max[r] = std::max(ring_deflection_max[r], pk.radial);
      }
    if (step % grid.output_stride == 0) {
      row.assign(1, t);
      row.insert(row.end(), ms.force.begin(), ms.force.end());
      for (std::size_t m = 0; m < nm; ++m)
        row.push_back(f_static[m] > 0 ? ms.force[m] / f_static[m] : NAN);
      row.insert(row.end(), ms.deflection.begin(), ms.deflection.end());
      op.bearing_forces(t, integ.u(), integ.v(), bf);
      row.insert(row.end(), bf.radial.begin(), bf.radial.end());
      row.insert(row.end(), bf.axial.begin(), bf.axial.end());
      if (sun_x >= 0) row.insert(row.end(), {integ.u()(sun_x), integ.u()(sun_y)});
      if (ramped) row.push_back(op.speed().speed(t) * 60 / (2 * kPi));
      if (quasi) {
        const std::vector<double>& fq = quasi->sample(t);
        row.insert(row.end(), fq.begin(), fq.end());
      }
      series.row(row);
    }
    if (vtk && step % s.vtk_stride == 0) vtk->write(op, t, integ.u(), integ.v(), ms);
  };

  // Silent nonsense gets a warning on stderr and a line in summary.json.
  std::vector<std::string> warnings;
  auto warn = [&warnings](const std::string& what) {
    log::warn(what);
    warnings.push_back(what);
  };
  if (grid.fastest_mesh_period > 0 && grid.dt > kMaxStepPerMeshPeriod * grid.fastest_mesh_period) {
    std::ostringstream msg;
    msg << "transient: the time step " << grid.dt << " s is longer than a fifth of the fastest "
        << "mesh period (" << grid.fastest_mesh_period
        << " s): the mesh stiffness variation is not resolved; use at least 5 (default 32) "
           "steps per mesh period";
    warn(msg.str());
  }

  Progress progress("transient", grid.steps, grid.duration);
  long step = 0;
  int newton_total = 0;
  long subdivided_steps = 0;  // steps retried in substeps (GeneralizedAlpha::advance)
  int deepest_level = 0;
  double first_subdivided_t = 0;
  double t = 0;
  bool interrupted_run = false;
  try {
    record(0, 0.0);
    for (step = 1; step <= grid.steps; ++step) {
      if (interrupted()) {
        interrupted_run = true;
        log::warn("interrupted at t = " + std::to_string(t) + " s; outputs so far are kept");
        break;
      }
      const double h = std::min(grid.dt, grid.duration - t);
      const StepReport rep = integ.advance(op, t, h);
      newton_total += rep.newton_iterations;
      if (rep.substeps > 1) {
        if (subdivided_steps++ == 0) first_subdivided_t = t;
        deepest_level = std::max(deepest_level, rep.subdivision_level);
      }
      t += h;
      if (!integ.u().allFinite())
        throw NumericalError("state is not finite (" + largest_motion(dofs, integ.u()) + ")");
      record(step, t);
      progress.update(step, t);
    }
  } catch (const NumericalError& e) {
    series.close();
    std::ostringstream msg;
    msg << "transient: step " << step << " (t = " << t << " s): " << e.what()
        << "; largest motion: " << largest_motion(dofs, integ.u()) << ". Outputs up to t = " << t
        << " s are in " << out_dir;
    throw NumericalError(msg.str());
  }
  const long done_steps = interrupted_run ? step - 1 : grid.steps;
  progress.finish(done_steps, t);
  series.close();
  if (subdivided_steps > 0) {
    std::ostringstream msg;
    msg << "transient: Newton did not converge in " << subdivided_steps << " of " << done_steps
        << " steps (first at t = " << first_subdivided_t
        << " s, e.g. contact state cycling); these steps were retried in substeps down to dt / "
        << (1L << deepest_level) << ", outputs stay on the dt grid";
    log::info(msg.str());
  }

  // Statistics.
  nlohmann::json j;
  nlohmann::json separated = nlohmann::json::object();
  for (std::size_t m = 0; m < nm; ++m) {
    const double share = recorded_steps > 0 ? double(separated_steps[m]) / recorded_steps : 0.0;
    separated[model.meshes[m].name] = share;
    if (share > kLargeSeparatedShare) {
      std::ostringstream msg;
      msg << "transient: mesh " << model.meshes[m].name << " was out of contact " << 100 * share
          << " % of the run (teeth separate: check loads, errors and damping)";
      warn(msg.str());
    }
  }
  nlohmann::json sharing = nullptr;
  if (!model.stages.empty()) {
    const PlanetaryStage& st0 = model.stages[0];
    sharing = load_sharing_json(periods[0], instant[0], instant[1], st0);
    // Per period: the stage coefficients and every planet's share N F_i / sum_k F_k.
    const std::size_t np = st0.planets.size();
    std::vector<std::string> head = {"period", "t_start_s", "load_sharing_sun_planet",
                                     "load_sharing_ring_planet"};
    for (std::size_t p = 0; p < np; ++p) head.push_back("share_sun_planet" + std::to_string(p + 1));
    for (std::size_t p = 0; p < np; ++p)
      head.push_back("share_ring_planet" + std::to_string(p + 1));
    output::CsvWriter table(out_dir + "/transient_load_sharing.csv", head);
    const auto& rows = periods[0].maxima();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      std::vector<double> row = {static_cast<double>(k + 1), periods[0].starts()[k]};
      std::vector<double> shares;
      for (const std::vector<int>* list : {&st0.sun_meshes, &st0.ring_meshes}) {
        std::vector<double> f;
        double sum = 0;
        for (int m : *list) f.push_back(rows[k][m]), sum += rows[k][m];
        row.push_back(load_sharing_coefficient(f));
        for (double fi : f) shares.push_back(sum > 0 ? np * fi / sum : NAN);
      }
      row.insert(row.end(), shares.begin(), shares.end());
      table.row(row);
    }
    table.close();
  }
  nlohmann::json dlf = nlohmann::json::object(), planet_factor = nlohmann::json::object();
  for (std::size_t m = 0; m < nm; ++m) {
    dlf[model.meshes[m].name] =
        output::json_number(f_static[m] > 0 ? force_max[m] / f_static[m] : NAN);
    if (model.meshes[m].stage >= 0)
      planet_factor[model.meshes[m].name] =
          output::json_number(f_stage_mean[m] > 0 ? force_max[m] / f_stage_mean[m] : NAN);
  }
  j["load_sharing"] = sharing;
  j["dynamic_load_factor"] = dlf;
  j["planet_mesh_load_factor"] = planet_factor;
  j["design_factors"] = design_factors(system, f_static);
  j["quasi_static"] = quasi ? quasi->summary(force_max) : nlohmann::json(nullptr);
  if (ramped) {
    const excitation::SpeedProfile& sp = op.speed();
    const double alpha = (sp.omega1 - sp.omega0) / (sp.t1 - sp.t0);
    const double rpm = 60 / (2 * kPi);
    j["speed_ramp"] = {{"from_rpm", sp.omega0 * rpm},
                       {"to_rpm", sp.omega1 * rpm},
                       {"start_s", sp.t0},
                       {"end_s", sp.t1},
                       {"reduced_inertia_kg_m2", op.reduced_inertia()},
                       {"inertia_torque_Nm", op.reduced_inertia() * alpha}};
  }
  j["steps"] = done_steps;
  j["dt_s"] = grid.dt;
  j["output_stride"] = grid.output_stride;
  j["sample_interval_s"] = grid.dt * grid.output_stride;
  j["duration_s"] = t;
  j["solver"] = s.solver;
  j["strategy"] = s.strategy;
  j["strategy_used"] = op.strategy();
  j["integrator"] = s.integrator;
  j["rho_inf"] = s.rho_inf;
  j["initial"] = s.initial;
  j["skip_s"] = s.skip;
  j["newton_iterations"] = newton_total;
  j["subdivided_steps"] = subdivided_steps;
  j["max_subdivision_level"] = deepest_level;
  j["factorizations"] = op.factorizations();
  j["interrupted"] = interrupted_run;
  j["out_of_contact_fraction"] = separated;
  j["warnings"] = warnings;
  j["static_mesh_force_N"] = f_static;
  for (std::size_t r = 0; r < nr; ++r)
    j["rings"].push_back({{"body", model.bodies[model.flexible_rings[r].body].name},
                          {ring_stress_key(model.flexible_rings[r]), ring_stress_max[r]},
                          {"max_radial_deflection_m", ring_deflection_max[r]},
                          {"sampled_every_steps", grid.output_stride}});
  nlohmann::json tables = {"transient_time_series.csv"};
  if (!model.stages.empty()) tables.push_back("transient_load_sharing.csv");
  if (vtk) tables.push_back("vtk/" + model.name + ".pvd");
  if (vtk) j["vtk_write_s"] = vtk->seconds();
  j["tables"] = tables;
  return j;
}

}  // namespace hygear
