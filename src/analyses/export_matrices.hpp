#pragma once
// hygear export: M, C, K and every mesh's coupling vector and mean stiffness in Matrix Market
// form, with the DOF map, so that users can check HyGear against MATLAB, SciPy or their codes.
#include <nlohmann/json.hpp>
#include <string>

#include "analyses/gear_system.hpp"

namespace hygear {

/// Writes M.mtx, C.mtx, K.mtx, dof_map.csv, meshes.csv, mesh_<name>_g.mtx into out_dir.
/// K = sum of elements (mean mesh stiffness, all meshes in contact) at the initial configuration;
/// K_mesh_m = k_m g_m g_m^T so K = K_0 + sum_m k_m g_m g_m^T. When the loads define the transient
/// (input speed, output, kinematics), also the time-varying system (time_varying_export.hpp).
nlohmann::json export_matrices(const GearSystem& system, const std::string& out_dir);

}  // namespace hygear
