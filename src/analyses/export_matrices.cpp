#include "analyses/export_matrices.hpp"

#include "analyses/time_varying_export.hpp"

#include "output/csv_writer.hpp"
#include "output/matrix_market.hpp"

namespace hygear {

nlohmann::json export_matrices(const GearSystem& system, const std::string& out_dir) {
  const Model& model = system.model();
  const Assembler& as = system.assembler();
  const DofMap& dofs = system.dofs();
  const Configuration c0 = Configuration::initial(model);
  SpMat K, C;
  as.assemble(as.elements(c0), K, &C);
  const std::string tag = "HyGear case " + model.name + ", " + std::to_string(dofs.size()) +
                          " DOFs, SI units (m, rad, kg, N); rows follow dof_map.csv";
  output::write_matrix_market(out_dir + "/M.mtx", SpMat(as.mass()), "mass matrix; " + tag);
  output::write_matrix_market(out_dir + "/C.mtx", C, "damping matrix; " + tag);
  output::write_matrix_market(out_dir + "/K.mtx", K,
                              "stiffness matrix (mean mesh stiffness); " + tag);
  {
    output::CsvWriter csv(out_dir + "/dof_map.csv", {"index", "body", "coordinate", "unit"});
    for (int i = 0; i < dofs.size(); ++i)
      csv.row({std::to_string(i), model.bodies[dofs.body_of(i)].name, dofs.coordinate(i),
               dofs.is_rotation(i) ? "rad" : "m"},
              {});
    csv.close();
  }
  nlohmann::json files = {"M.mtx", "C.mtx", "K.mtx", "dof_map.csv", "meshes.csv"};
  output::CsvWriter meshes(out_dir + "/meshes.csv", {"mesh", "gear_a", "gear_b", "coupling_file",
                                                     "stiffness_N_per_m", "transmission_error_m"});
  const std::vector<MeshCoupling> mcs = as.mesh_couplings(c0);
  for (std::size_t m = 0; m < mcs.size(); ++m) {
    Vec g = Vec::Zero(dofs.size());
    for (std::size_t i = 0; i < mcs[m].dofs.size(); ++i) g(mcs[m].dofs[i]) += mcs[m].g(i);
    const GearMesh& mesh = model.meshes[m];
    const std::string file = "mesh_" + mesh.name + "_g.mtx";
    output::write_matrix_market(out_dir + "/" + file, g,
                                "coupling vector g of mesh " + mesh.name +
                                    ": deflection = g . q; K_mesh = k g g^T; " + tag);
    meshes.row({mesh.name, model.bodies[mesh.body_a].name, model.bodies[mesh.body_b].name, file},
               {mesh.stiffness, mesh.error});
    files.push_back(file);
  }
  meshes.close();
  nlohmann::json out = {{"dofs", dofs.size()}, {"files", files}};
  // The transient's time-varying equations (doc/export-format.md), when the loads define them.
  if (const std::string why = time_varying_export_obstacle(system); why.empty())
    out["time_varying_system"] = export_time_varying_system(system, out_dir);
  else
    out["time_varying_system"] = "not written: " + why;
  return out;
}

}  // namespace hygear
