#pragma once
// Test support: run meshes/make_ring_mesh.py (Debian's python3-gmsh) into a temporary folder
// that is removed again whatever happens, and read the result with the gmsh reader.
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/gmsh_reader.hpp"
#include "support/case_text.hpp"

namespace hygear::test {

class RingMeshScript {
 public:
  RingMeshScript() = default;
  RingMeshScript(const RingMeshScript&) = delete;
  RingMeshScript& operator=(const RingMeshScript&) = delete;

  /// Runs the script with args (plus -o) and returns the mesh file's path (removed with this
  /// object).
  std::string file(const std::string& args) {
    const std::string file = (dir_.path() / ("mesh" + std::to_string(count_++) + ".msh")).string();
    const std::string cmd = "/usr/bin/python3 " + std::string(HYGEAR_SOURCE_DIR) +
                            "/meshes/make_ring_mesh.py " + args + " -o " + file + " > /dev/null";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
    return file;
  }

  /// Runs the script with args (plus -o) and reads its mesh with the requirements.
  SolidMesh mesh(const std::string& args, const io::GmshRequirements& requirements) {
    return io::read_gmsh(file(args), requirements);
  }

  /// A path in the folder (for files a test writes itself).
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }

 private:
  TempFolder dir_;
  int count_ = 0;
};

}  // namespace hygear::test
