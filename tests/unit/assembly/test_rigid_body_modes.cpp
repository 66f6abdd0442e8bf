// assembly/rigid_body_modes: the six rigid motions as DOF vectors, the near-null space handed to
// algebraic multigrid. A rim's elements must not resist them: K_rim q = 0 for every column, on a
// beam rim (w, u, psi in the node's polar frame), a plane-stress and a 3-D solid rim.
#include <catch2/catch.hpp>

#include "analyses/gear_system.hpp"
#include "assembly/rigid_body_modes.hpp"
#include "io/case_reader.hpp"
#include "support/case_text.hpp"
#include "support/planetary_cases.hpp"
#include "support/ring_mesh_script.hpp"

using namespace hygear;

namespace {

// Stiffness of the rim's own elements (kind Ring) alone: the rest zeroed on the same pattern.
SpMat rim_element_stiffness(const GearSystem& s) {
  std::vector<Element> els = s.assembler().elements(Configuration::initial(s.model()));
  for (Element& e : els)
    if (e.kind != ElementKind::Ring) e.k.setZero();
  SpMat K;
  s.assembler().assemble(els, K, nullptr);
  return K;
}

// Largest |K q| / (|K| |q|) over the modes' columns.
double rigid_residual(const SpMat& K, const Mat& modes) {
  const double scale = Mat(K).cwiseAbs().maxCoeff();
  double worst = 0;
  for (int c = 0; c < modes.cols(); ++c)
    worst = std::max(worst, (K * modes.col(c)).cwiseAbs().maxCoeff() /
                                (scale * modes.col(c).cwiseAbs().maxCoeff()));
  return worst;
}

}  // namespace

TEST_CASE("rigid-body modes of a free beam rim: the rim's elements do not resist them",
          "[assembly][rigid_body_modes]") {
  const io::Case c = io::read_case(std::string(HYGEAR_SOURCE_DIR) + "/cases/nafems-ring", {});
  const GearSystem s(c.model);
  const Mat modes = rigid_body_modes(s.model(), s.dofs());
  REQUIRE(modes.rows() == s.dofs().size());
  CHECK(modes.cols() == 3);  // planar: x, y, rz
  CHECK(rigid_residual(rim_element_stiffness(s), modes) < 1e-12);
  CHECK(node_block_size(s.model(), s.dofs()) == 1);
  // and they are independent
  CHECK(Eigen::FullPivLU<Mat>(modes).rank() == 3);
}

TEST_CASE("rigid-body modes of plane-stress and 3-D solid rims in a planetary gear",
          "[assembly][rigid_body_modes]") {
  test::RingMeshScript script;
  for (const int dim : {2, 3}) {
    SECTION("dimension " + std::to_string(dim)) {
      std::string args =
          "--teeth 12 --module 0.0252043 --pressure-angle 24.6 --rim 0.015 --size 0.05 --dim " +
          std::to_string(dim);
      if (dim == 3) args += " --face-width 0.02 --layers 1";
      const std::string rim = "flexible_rings:\n  - body: ring\n    rim: " +
                              std::string(dim == 3 ? "solid" : "plane_stress") +
                              "\n    mesh: " + script.file(args) +
                              "\n    face_width: 0.02\n    foundation: {radial: 1.0e9, tangential: "
                              "1.0e9, axial: 1.0e9}\n";
      const GearSystem s(
          test::case_from_yaml(test::lin_parker_loaded(false, "full") + rim, {"model.ring=fe"})
              .model);
      const Mat modes = rigid_body_modes(s.model(), s.dofs());
      CHECK(modes.cols() == 6);  // the full DOF set carries all six
      CHECK(Eigen::FullPivLU<Mat>(modes).rank() == 6);
      CHECK(rigid_residual(rim_element_stiffness(s), modes) < 1e-10);
      if (dim == 3) CHECK(node_block_size(s.model(), s.dofs()) == (s.dofs().size() % 3 ? 1 : 3));
    }
  }
}
