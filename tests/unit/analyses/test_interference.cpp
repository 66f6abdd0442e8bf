// The interference diagram's phasing rule (l z +- n = 0 mod N: which nodal diameters a
// planet-mesh harmonic excites) against hand-worked examples and the literal rule, and where a
// mode group sits on the diagram (analyses/interference.hpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "analyses/interference.hpp"

using namespace hygear;

namespace {

// The rule as written: harmonic l of N phased planets (z teeth) excites n iff l z + n or
// l z - n is a multiple of N.
bool literal_rule(int l, int z, int planets, int n) {
  const long a = long(l) * z + n, b = long(l) * z - n;
  return a % planets == 0 || b % planets == 0;
}

std::vector<int> by_literal_rule(int l, int z, int planets, int max_n) {
  std::vector<int> out;
  for (int n = 0; n <= max_n; ++n)
    if (literal_rule(l, z, planets, n)) out.push_back(n);
  return out;
}

ModeGroup group(const std::string& type, int ring_harmonic = -1, double ring_share = 0) {
  ModeGroup g;
  g.modes = {0};
  g.frequency_hz = 100;
  g.type = type;
  g.ring_harmonic = ring_harmonic;
  g.ring_share = ring_share;
  g.ring_harmonic_share = ring_harmonic >= 0 ? 0.9 : 0;
  return g;
}

}  // namespace

TEST_CASE("phasing residues by hand: z_s 21 / z_r 99 on 3 planets, 21 / 79 on 4 and 5",
          "[analyses][interference]") {
  SECTION("N = 3, z_s = 21, z_r = 99: every harmonic is class 0 (rotational; n = 0, 3, 6, ...)") {
    for (int l = 1; l <= 3; ++l) {
      CHECK(phasing_residue(l, 21, 3) == 0);
      CHECK(phasing_residue(l, 99, 3) == 0);
    }
    CHECK(nodal_diameters_in_class(0, 3, 9) == std::vector<int>{0, 3, 6, 9});
    CHECK(nodal_diameters_in_class(1, 3, 9) == std::vector<int>{1, 2, 4, 5, 7, 8});
  }
  SECTION("N = 4, z_s = 21, z_r = 79: l = 1, 2, 3, 4 -> classes 1, 2, 1, 0") {
    const int expected[] = {1, 2, 1, 0};
    for (int l = 1; l <= 4; ++l) {
      INFO("l = " << l);
      CHECK(phasing_residue(l, 21, 4) == expected[l - 1]);
      CHECK(phasing_residue(l, 79, 4) == expected[l - 1]);  // 21 + 79 = 100 = 0 mod 4
    }
    CHECK(nodal_diameters_in_class(1, 4, 9) == std::vector<int>{1, 3, 5, 7, 9});
    CHECK(nodal_diameters_in_class(2, 4, 9) == std::vector<int>{2, 6});
    CHECK(nodal_diameters_in_class(0, 4, 9) == std::vector<int>{0, 4, 8});
  }
  SECTION("N = 5, z_s = 21, z_r = 79: l = 1..5 -> classes 1, 2, 2, 1, 0") {
    const int expected[] = {1, 2, 2, 1, 0};
    for (int l = 1; l <= 5; ++l) {
      INFO("l = " << l);
      CHECK(phasing_residue(l, 21, 5) == expected[l - 1]);
      CHECK(phasing_residue(l, 79, 5) == expected[l - 1]);
    }
    CHECK(nodal_diameters_in_class(2, 5, 12) == std::vector<int>{2, 3, 7, 8, 12});
    CHECK(nodal_diameters_in_class(1, 5, 12) == std::vector<int>{1, 4, 6, 9, 11});
  }
  SECTION("the classes are the ones the literal rule l z +- n = 0 (mod N) picks") {
    for (int planets = 3; planets <= 7; ++planets)
      for (int z : {17, 21, 23, 61, 79, 99})
        for (int l = 1; l <= 6; ++l) {
          INFO("N " << planets << " z " << z << " l " << l);
          CHECK(nodal_diameters_in_class(phasing_residue(l, z, planets), planets, 30) ==
                by_literal_rule(l, z, planets, 30));
        }
  }
  SECTION("folded residues: n and -n, n and n + N are one class") {
    CHECK(folded_residue(0, 4) == 0);
    CHECK(folded_residue(3, 4) == 1);
    CHECK(folded_residue(-1, 4) == 1);
    CHECK(folded_residue(7, 5) == 2);
    CHECK(folded_residue(-7, 5) == 2);
    CHECK(folded_residue(3, 6) == 3);
  }
}

TEST_CASE("a mode group's place on the interference diagram", "[analyses][interference]") {
  SECTION("lumped: the residues the type implies") {
    CHECK(mode_nodal_class(group("rotational"), 4).residues == std::vector<int>{0});
    CHECK(mode_nodal_class(group("translational"), 4).residues == std::vector<int>{1});
    CHECK(mode_nodal_class(group("planet"), 4).residues == std::vector<int>{2});
    CHECK(mode_nodal_class(group("planet"), 5).residues == std::vector<int>{2});
    CHECK(mode_nodal_class(group("planet"), 6).residues == std::vector<int>{2, 3});
    CHECK(mode_nodal_class(group("planet"), 3).residues.empty());  // none with 3 planets
    const ModeNodalClass c = mode_nodal_class(group("rotational"), 4);
    CHECK(c.basis == "mode type");
    CHECK(c.nodal_diameter == -1);
    const ModeNodalClass other = mode_nodal_class(group("other"), 4);
    CHECK(other.residues.empty());
    CHECK(other.basis == "none");
  }
  SECTION("FE ring: its dominant harmonic, the class from it") {
    const ModeNodalClass ring = mode_nodal_class(group("ring", 5, 0.99), 3);
    CHECK(ring.nodal_diameter == 5);
    CHECK(ring.residues == std::vector<int>{1});  // 5 = -1 (mod 3)
    CHECK(ring.basis == "ring harmonic");
    const ModeNodalClass rot = mode_nodal_class(group("rotational", 3, 0.2), 3);
    CHECK(rot.residues == std::vector<int>{0});
    // A mixed mode keeps the ring's harmonic on the diagram but no class.
    const ModeNodalClass mixed = mode_nodal_class(group("other", 2, 0.3), 3);
    CHECK(mixed.nodal_diameter == 2);
    CHECK(mixed.residues.empty());
    CHECK(mixed.basis == "ring harmonic, mixed mode");
    // A ring that barely moves gives no nodal diameter.
    const ModeNodalClass still = mode_nodal_class(group("translational", 4, 1e-9), 3);
    CHECK(still.nodal_diameter == -1);
    CHECK(still.residues == std::vector<int>{1});
  }
  SECTION("the rule rules out only a known class that differs") {
    const ModeNodalClass ring = mode_nodal_class(group("ring", 4, 0.99), 4);  // class 0
    CHECK(phasing_allows(ring, 0));
    CHECK_FALSE(phasing_allows(ring, 1));
    CHECK_FALSE(phasing_allows(ring, 2));
    CHECK(phasing_allows(ring, -1));  // no rule (unequal spacing)
    CHECK(phasing_allows(mode_nodal_class(group("other"), 4), 2));
    const ModeNodalClass planet6 = mode_nodal_class(group("planet"), 6);
    CHECK(phasing_allows(planet6, 3));
    CHECK_FALSE(phasing_allows(planet6, 1));
  }
}

TEST_CASE("the ring's energy share in the class a harmonic excites", "[analyses][interference]") {
  ModeGroup g = group("other", 4, 0.5);
  g.ring_harmonic_shares = {0.05, 0.1, 0.15, 0.2, 0.5};  // n = 0..4
  // N = 3: class 0 = {0, 3}, class 1 = {1, 2, 4}.
  CHECK(ring_class_share(g, 0, 3) == Approx(0.25));
  CHECK(ring_class_share(g, 1, 3) == Approx(0.75));
  // N = 4: class 0 = {0, 4}, 1 = {1, 3}, 2 = {2}.
  CHECK(ring_class_share(g, 0, 4) == Approx(0.55));
  CHECK(ring_class_share(g, 1, 4) == Approx(0.3));
  CHECK(ring_class_share(g, 2, 4) == Approx(0.15));
  CHECK(std::isnan(ring_class_share(group("other"), 0, 3)));  // no ring motion
}
