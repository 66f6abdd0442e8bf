// Requirement (issue 12, item 4): the modal strain-energy shares of a rigid-body mode are 0 (they
// were rounding over rounding, values like -4.6), and every elastic mode's shares sum to 1 with
// none negative (no carrier-frame softening in these cases), the lowest drivetrain modes included.
#include <catch2/catch.hpp>

#include "analyses/modal_analysis.hpp"
#include "support/case_text.hpp"

using namespace hygear;

TEST_CASE("modal strain energy: zeros for the rigid-body mode, shares summing to 1 otherwise",
          "[verification][modal]") {
  for (const char* name : {"cases/wtg-1.5mw", "cases/wtg-1.5mw-drivetrain"}) {
    INFO(name);
    GearSystem system(io::read_case(test::source_path(name)).model);
    ModalSettings s;
    s.method = "dense";
    const ModalResult r = compute_modes(system, Configuration::initial(system.model()), s);
    REQUIRE(r.frequencies_hz(0) < 1e-3);  // the drive train's free rotation
    CHECK(r.strain_energy.col(0).cwiseAbs().maxCoeff() == 0.0);
    for (int m = 1; m < r.strain_energy.cols(); ++m) {
      INFO("mode " << m + 1 << " at " << r.frequencies_hz(m) << " Hz");
      CHECK(r.strain_energy.col(m).sum() == Approx(1.0).epsilon(1e-8));
      CHECK(r.strain_energy.col(m).minCoeff() >= -1e-9);
    }
  }
}
