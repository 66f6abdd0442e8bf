#include "analyses/static_analysis.hpp"

#include <cmath>
#include <sstream>

#include "analyses/bearing_force.hpp"
#include "analyses/ring_results.hpp"
#include "assembly/rigid_body_modes.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"
#include "linsolve/sparse_solver.hpp"
#include "output/csv_writer.hpp"
#include "output/json_file.hpp"

namespace hygear {

namespace {

constexpr int kMaxActiveSetPasses = 60;

// Holds dof at zero: row and column replaced by the identity (pattern unchanged).
void hold_dof(SpMat& K, Vec& f, int dof) {
  for (int j = 0; j < K.outerSize(); ++j)
    for (SpMat::InnerIterator it(K, j); it; ++it)
      if (it.row() == dof || j == dof) it.valueRef() = (it.row() == j) ? 1.0 : 0.0;
  f(dof) = 0;
}

int held_dof(const GearSystem& system) {
  const Model& m = system.model();
  if (!m.loads.input || !m.loads.output)
    throw InputError(m.source_file, 0, "loads",
                     "static analysis needs loads.input (body, torque) and loads.output (body)");
  const int d = system.rotation_dof(m.loads.output->body);
  if (d < 0)
    throw InputError(m.source_file, 0, "loads.output.body", "the output body has no rotation DOF");
  return d;
}

}  // namespace

struct StaticSolver::Solver {
  std::unique_ptr<linsolve::SparseSolver> sparse;
  bool analysed = false;
};

StaticSolver::StaticSolver(const GearSystem& system, const StaticSettings& settings,
                           bool with_errors)
    : system_(system),
      settings_(settings),
      with_errors_(with_errors),
      solver_(std::make_unique<Solver>()) {
  const Model& model = system.model();
  const Assembler& as = system.assembler();
  held_ = held_dof(system);
  input_ = system.rotation_dof(model.loads.input->body);
  // The FE rings' elements never change; everything else may with the configuration.
  std::vector<Element> els = as.elements(Configuration::initial(model));
  const int nm = static_cast<int>(model.meshes.size());
  for (std::size_t e = 0; e < els.size(); ++e) {
    const bool fixed = els[e].kind == ElementKind::Ring ||
                       els[e].kind == ElementKind::RingSupport ||
                       els[e].kind == ElementKind::Housing;
    if (fixed) continue;
    if (static_cast<int>(e) >= nm) varying_.push_back(static_cast<int>(e));
    els[e].k.setZero();
  }
  as.assemble(els, constant_, nullptr);
  solver_->sparse = linsolve::make_solver(settings.solver);
  if (settings.solver == "petsc")  // its Krylov solvers' multigrid (doc/petsc.md)
    solver_->sparse->set_near_null_space(rigid_body_modes(model, system.dofs()),
                                         node_block_size(model, system.dofs()));
}

StaticSolver::~StaticSolver() = default;

StaticState StaticSolver::solve(const Configuration& config,
                                const std::vector<double>& body_rotation,
                                const InstantLoads* instant) {
  const Model& model = system_.model();
  const Assembler& as = system_.assembler();
  const std::vector<MeshCoupling> mcs = as.mesh_couplings(config);
  const std::size_t nm = mcs.size();
  std::vector<Element> varying;
  for (const int e : varying_) varying.push_back(as.element(e, config));

  StaticState s;
  s.mesh_error.assign(nm, 0.0);
  for (std::size_t m = 0; m < nm && with_errors_; ++m)
    s.mesh_error[m] = model.meshes[m].error + mesh_position_error(model, static_cast<int>(m),
                                                                  mcs[m], config, body_rotation);
  if (instant && with_errors_)
    for (std::size_t m = 0; m < nm; ++m) s.mesh_error[m] += instant->extra_error[m];
  s.in_contact.assign(nm, true);
  const Vec weight = system_.gravity_load(config);
  auto scatter = [](const Element& el, const std::vector<int>& slots, double* values) {
    const int d = static_cast<int>(el.dofs.size());
    for (int j = 0; j < d; ++j)
      for (int i = 0; i < d; ++i) values[slots[j * d + i]] += el.k(i, j);
  };

  for (s.iterations = 1; s.iterations <= kMaxActiveSetPasses; ++s.iterations) {
    std::vector<double> factor(nm);
    for (std::size_t m = 0; m < nm; ++m)
      factor[m] = (s.in_contact[m] ? 1.0 : kSeparatedMeshFactor) *
                  (instant ? instant->stiffness_factor[m] : 1.0);
    auto stiffness = [&] {  // constant part plus this pass's meshes and varying elements
      SpMat K = constant_;
      for (std::size_t m = 0; m < nm; ++m)
        scatter(as.mesh_element(static_cast<int>(m), mcs[m], factor[m]),
                as.mesh_slots(static_cast<int>(m), mcs[m]), K.valuePtr());
      for (std::size_t v = 0; v < varying.size(); ++v)
        scatter(varying[v], as.slots(varying_[v]), K.valuePtr());
      return K;
    };
    SpMat K = stiffness();
    Vec f = weight;
    if (input_ >= 0) f(input_) += instant ? instant->input_torque : model.loads.input->torque;
    // Transmission errors load the meshes: K q = f + sum_m k_m e_m g_m.
    for (std::size_t m = 0; m < nm; ++m) {
      const double k = as.mesh_stiffness(static_cast<int>(m), mcs[m], factor[m]);
      for (std::size_t i = 0; i < mcs[m].dofs.size(); ++i)
        f(mcs[m].dofs[i]) += k * s.mesh_error[m] * mcs[m].g(i);
    }
    // The reaction on the held DOF needs its column of K (symmetric: its row) before holding.
    const Vec held_column = K.col(held_);
    const double f_held = f(held_);
    hold_dof(K, f, held_);
    try {
      if (!solver_->analysed) solver_->sparse->analyze_pattern(K), solver_->analysed = true;
      solver_->sparse->factorize(K);
    } catch (const NumericalError& e) {
      throw NumericalError(std::string("static equilibrium: stiffness matrix is singular with ") +
                           system_.dofs().label(held_) + " held (" + e.what() + "); " +
                           describe_null_space(stiffness(), system_.dofs()));  // unheld
    }
    s.q = solver_->sparse->solve(f);
    if (!s.q.allFinite()) throw NumericalError("static equilibrium: solution is not finite");

    s.mesh_force.assign(nm, 0);
    s.mesh_deflection.assign(nm, 0);
    std::vector<bool> next(nm, true);
    for (std::size_t m = 0; m < nm; ++m) {
      double d = -s.mesh_error[m];
      for (std::size_t i = 0; i < mcs[m].dofs.size(); ++i) d += mcs[m].g(i) * s.q(mcs[m].dofs[i]);
      s.mesh_deflection[m] = d;
      s.mesh_force[m] = as.mesh_stiffness(static_cast<int>(m), mcs[m], factor[m]) * d;
      next[m] = !(settings_.contact_loss && model.meshes[m].contact_loss) || d > 0;
    }
    // Reaction on the held DOF: R = K q - f (f: input torque and error loads).
    s.output_torque = held_column.dot(s.q) - f_held;
    if (next == s.in_contact) {
      // Separated meshes transmit nothing (their regularising stiffness is numerical only).
      for (std::size_t m = 0; m < nm; ++m)
        if (!s.in_contact[m]) s.mesh_force[m] = 0;
      return s;
    }
    s.in_contact = next;
  }
  throw NumericalError("static equilibrium: contact state did not settle after " +
                       std::to_string(kMaxActiveSetPasses) + " active-set passes");
}

StaticState solve_static(const GearSystem& system, const Configuration& config,
                         const std::vector<double>& body_rotation, const StaticSettings& settings) {
  return StaticSolver(system, settings).solve(config, body_rotation);
}

StageSharing stage_sharing(const Model& model, int stage, const StaticState& state) {
  const PlanetaryStage& st = model.stages[stage];
  StageSharing s;
  for (int m : st.sun_meshes) s.sun_planet_forces.push_back(state.mesh_force[m]);
  for (int m : st.ring_meshes) s.ring_planet_forces.push_back(state.mesh_force[m]);
  s.sun_planet = load_sharing_coefficient(s.sun_planet_forces);
  s.ring_planet = load_sharing_coefficient(s.ring_planet_forces);
  s.system = std::max(s.sun_planet, s.ring_planet);
  if (std::isnan(s.sun_planet) || std::isnan(s.ring_planet)) s.system = NAN;
  return s;
}

namespace {

nlohmann::json sharing_json(const StageSharing& s) {
  return {{"load_sharing",
           {{"sun_planet", output::json_number(s.sun_planet)},
            {"ring_planet", output::json_number(s.ring_planet)},
            {"system", output::json_number(s.system)}}},
          {"planet_forces_N",
           {{"sun_planet", s.sun_planet_forces}, {"ring_planet", s.ring_planet_forces}}}};
}

void write_mesh_table(const GearSystem& system, const StaticState& s, const std::string& path) {
  const Model& model = system.model();
  output::CsvWriter csv(path, {"mesh", "gear_a", "gear_b", "flank", "in_contact", "force_N",
                               "deflection_m", "error_m", "stiffness_N_per_m"});
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const GearMesh& g = model.meshes[m];
    csv.row({g.name, model.bodies[g.body_a].name, model.bodies[g.body_b].name,
             std::to_string(system.assembler().flank(static_cast<int>(m))),
             s.in_contact[m] ? "1" : "0"},
            {s.mesh_force[m], s.mesh_deflection[m], s.mesh_error[m], g.stiffness});
  }
  csv.close();
}

// Bearing loads (static_bearings.csv) and their summary entries.
nlohmann::json write_bearing_table(const GearSystem& system, const Configuration& config,
                                   const StaticState& s, const std::string& path) {
  const Model& model = system.model();
  const std::vector<Vec3> f = static_bearing_forces(system, config, s.q);
  output::CsvWriter csv(
      path, {"bearing", "body", "force_x_N", "force_y_N", "force_z_N", "radial_N", "axial_N",
             "radial_stiffness_x_N_per_m", "radial_stiffness_y_N_per_m"});
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t b = 0; b < f.size(); ++b) {
    const Bearing& br = model.bearings[b];
    const double radial = std::hypot(f[b].x(), f[b].y());
    csv.row({br.name, model.bodies[br.body].name},
            {f[b].x(), f[b].y(), f[b].z(), radial, f[b].z(), br.stiffness[0], br.stiffness[1]});
    j[br.name] = {{"radial_N", radial}, {"axial_N", f[b].z()}};
  }
  csv.close();
  return j;
}

// Deflection lines of the FE shafts (static_shafts.csv): every node's displacement and slopes.
void write_shaft_table(const GearSystem& system, const StaticState& s, const std::string& path) {
  const Model& model = system.model();
  output::CsvWriter csv(path, {"shaft", "node", "z_m", "u_x_m", "u_y_m", "u_z_m", "theta_x_rad",
                               "theta_y_rad", "theta_z_rad"});
  for (const ShaftLine& line : model.shaft_lines)
    for (std::size_t i = 0; i < line.nodes.size(); ++i) {
      std::vector<double> row = {line.positions[i]};
      for (int k = 0; k < 6; ++k) {
        const int d = system.dofs().index(line.nodes[i], static_cast<Axis>(k));
        row.push_back(d >= 0 ? s.q(d) : 0.0);
      }
      csv.row({line.name, model.bodies[line.nodes[i]].name}, row);
    }
  csv.close();
}

}  // namespace

nlohmann::json run_static_analysis(GearSystem& system, const StaticSettings& settings,
                                   const std::string& out_dir) {
  const Model& model = system.model();
  held_dof(system);
  if (!system.has_kinematics())
    throw InputError(
        model.source_file, 0, "loads",
        "the train between loads.input and loads.output is not a single-DOF "
        "mechanism; " +
            [&] {
              SpMat K;
              system.assembler().assemble(
                  system.assembler().elements(Configuration::initial(model)), K, nullptr);
              return describe_null_space(K, system.dofs());
            }());

  const Configuration ref = system.configuration_at(settings.carrier_angle);
  const int c0 = model.stages.empty() ? -1 : system.rotation_dof(model.stages[0].carrier);
  const double carrier_ratio = c0 >= 0 ? system.kinematics()(c0) : 1.0;
  auto rotations_at = [&](double carrier_angle) {
    return system.body_rotations(carrier_angle / carrier_ratio);
  };
  StaticSolver solver(system, settings);
  const StaticState s = solver.solve(ref, rotations_at(settings.carrier_angle));
  write_mesh_table(system, s, out_dir + "/static_mesh_forces.csv");

  nlohmann::json j;
  const int out = system.rotation_dof(model.loads.output->body);
  const double ratio = system.kinematics()(out);
  j["input_torque_Nm"] = model.loads.input->torque;
  j["output_torque_Nm"] = s.output_torque;
  j["speed_ratio_output_per_input"] = ratio;
  j["carrier_angle_deg"] = rad2deg(settings.carrier_angle);
  j["active_set_passes"] = s.iterations;
  nlohmann::json meshes = nlohmann::json::object();
  for (std::size_t m = 0; m < model.meshes.size(); ++m)
    meshes[model.meshes[m].name] = {{"force_N", s.mesh_force[m]},
                                    {"in_contact", static_cast<bool>(s.in_contact[m])},
                                    {"flank", system.assembler().flank(static_cast<int>(m))}};
  j["meshes"] = meshes;
  j["tables"] = {"static_mesh_forces.csv"};
  if (!model.bearings.empty()) {
    j["bearings"] = write_bearing_table(system, ref, s, out_dir + "/static_bearings.csv");
    j["tables"].push_back("static_bearings.csv");
  }
  if (!model.shaft_lines.empty()) {
    write_shaft_table(system, s, out_dir + "/static_shafts.csv");
    j["tables"].push_back("static_shafts.csv");
  }
  if (!model.loads.gravity.isZero())
    j["gravity_m_per_s2"] = {model.loads.gravity.x(), model.loads.gravity.y(),
                             model.loads.gravity.z()};
  for (std::size_t r = 0; r < model.flexible_rings.size(); ++r) {
    const std::string name =
        r == 0 ? "static_ring.csv" : "static_ring" + std::to_string(r + 1) + ".csv";
    j["rings"].push_back(write_ring_table(system, static_cast<int>(r), s.q, out_dir + "/" + name));
    j["rings"].back()["table"] = name;
    j["tables"].push_back(name);
  }
  if (model.stages.empty()) return j;

  nlohmann::json stages = nlohmann::json::array();
  for (std::size_t st = 0; st < model.stages.size(); ++st) {
    nlohmann::json sj = sharing_json(stage_sharing(model, static_cast<int>(st), s));
    sj["stage"] = model.stages[st].name;
    stages.push_back(sj);
  }
  j["load_sharing"] = stages[0]["load_sharing"];
  j["planet_forces_N"] = stages[0]["planet_forces_N"];
  j["stages"] = stages;

  // Sun-centre trajectory over revolutions of the first carrier (seed paper Figs 10-11).
  const int steps = settings.revolution_steps * settings.revolutions;
  if (steps > 0) {
    const PlanetaryStage& st = model.stages[0];
    const int N = static_cast<int>(st.planets.size());
    std::vector<std::string> header = {"carrier_angle_deg", "sun_x_m", "sun_y_m",
                                       "load_sharing_sun_planet", "load_sharing_ring_planet"};
    for (int p = 0; p < N; ++p) header.push_back("F_sun_planet" + std::to_string(p + 1) + "_N");
    for (int p = 0; p < N; ++p) header.push_back("F_ring_planet" + std::to_string(p + 1) + "_N");
    output::CsvWriter csv(out_dir + "/static_sun_trajectory.csv", header);
    const int sx = system.dofs().index(st.sun, Axis::X), sy = system.dofs().index(st.sun, Axis::Y);
    double max_sp = 0, max_rp = 0, sum_sys = 0;
    for (int k = 0; k < steps; ++k) {
      const double phi = 2 * kPi * k / settings.revolution_steps;
      const StaticState sk = solver.solve(system.configuration_at(phi), rotations_at(phi));
      const StageSharing sh = stage_sharing(model, 0, sk);
      std::vector<double> row = {rad2deg(phi), sx >= 0 ? sk.q(sx) : 0.0, sy >= 0 ? sk.q(sy) : 0.0,
                                 sh.sun_planet, sh.ring_planet};
      row.insert(row.end(), sh.sun_planet_forces.begin(), sh.sun_planet_forces.end());
      row.insert(row.end(), sh.ring_planet_forces.begin(), sh.ring_planet_forces.end());
      csv.row(row);
      max_sp = std::max(max_sp, sh.sun_planet);
      max_rp = std::max(max_rp, sh.ring_planet);
      sum_sys += sh.system;
    }
    csv.close();
    j["revolution"] = {{"steps", steps},
                       {"revolutions", settings.revolutions},
                       {"load_sharing_max",
                        {{"sun_planet", output::json_number(max_sp)},
                         {"ring_planet", output::json_number(max_rp)},
                         {"system", output::json_number(std::max(max_sp, max_rp))}}},
                       {"load_sharing_system_mean", output::json_number(sum_sys / steps)}};
    j["tables"].push_back("static_sun_trajectory.csv");
  }
  return j;
}

}  // namespace hygear
