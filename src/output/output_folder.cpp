#include "output/output_folder.hpp"

#include <filesystem>

namespace hygear::output {

namespace fs = std::filesystem;

namespace {
bool starts_with(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(0, p.size(), p) == 0;
}
bool ends_with(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}
}  // namespace

bool is_result_file_name(const std::string& file, bool in_vtk) {
  std::string name = file;
  if (ends_with(name, ".part")) name.resize(name.size() - 5);
  if (in_vtk) return ends_with(name, ".pvd") || ends_with(name, ".vtp");
  if (name == "summary.json" || name == "dof_map.csv" || name == "meshes.csv" || name == "M.mtx" ||
      name == "C.mtx" || name == "K.mtx")
    return true;
  if (ends_with(name, ".csv"))  // the analyses' tables (static_*, modal_*, transient_*)
    return starts_with(name, "static_") || starts_with(name, "modal_") ||
           starts_with(name, "transient_");
  return starts_with(name, "mesh_") && ends_with(name, "_g.mtx");  // export's coupling vectors
}

int clear_result_files(const std::string& dir) {
  int removed = 0;
  for (const bool in_vtk : {false, true}) {
    const fs::path folder = in_vtk ? fs::path(dir) / "vtk" : fs::path(dir);
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
      std::error_code ignored;
      if (!e.is_regular_file(ignored) && !e.is_symlink(ignored)) continue;
      if (is_result_file_name(e.path().filename().string(), in_vtk) && fs::remove(e, ignored))
        ++removed;
    }
  }
  return removed;
}

}  // namespace hygear::output
