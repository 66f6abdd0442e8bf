#include "analyses/excitation_orders.hpp"

#include <algorithm>
#include <cmath>

namespace hygear {

namespace {

/// Two frequencies per rpm are one order when they agree to this relative tolerance.
constexpr double kSameOrder = 1e-9;

bool same(double a, double b) {
  return std::abs(a - b) <= kSameOrder * std::max(std::abs(a), std::abs(b));
}

bool equally_spaced(std::vector<double> angles) {
  const std::size_t n = angles.size();
  if (n < 2) return false;
  for (double& a : angles) a = std::fmod(std::fmod(a, 2 * kPi) + 2 * kPi, 2 * kPi);
  std::sort(angles.begin(), angles.end());
  for (std::size_t i = 0; i < n; ++i) {
    const double next = i + 1 < n ? angles[i + 1] : angles[0] + 2 * kPi;
    if (std::abs(next - angles[i] - 2 * kPi / n) > 1e-9) return false;
  }
  return true;
}

// The residue class the l-th harmonic of a stage's phased planet meshes excites (Parker 2000),
// -1 without a phasing rule (fewer than 3 planets, no sun teeth, unequal spacing).
int stage_residue(const Model& model, const PlanetaryStage& st, int l) {
  const int n = static_cast<int>(st.planets.size());
  const int zs = model.bodies[st.sun].teeth;
  if (n < 3 || zs <= 0 || !equally_spaced(st.planet_angles)) return -1;
  return phasing_residue(l, zs, n);
}

// Parker (2000): the l-th harmonic of a stage's phased planet meshes excites only rotational
// modes when l z_s = 0 (mod N), only translational modes when l z_s = +-1 (mod N), and only
// planet modes otherwise (equally spaced planets; the FE ring's and parallel stages' coupling
// makes modes "other", which any harmonic may excite).
std::vector<std::string> phasing_rule(int residue) {
  if (residue < 0) return {};
  if (residue == 0) return {"rotational", "other", "ring"};
  if (residue == 1) return {"translational", "other", "ring"};
  return {"planet", "other", "ring"};
}

}  // namespace

int folded_residue(long n, int planets) {
  const long r = ((n % planets) + planets) % planets;
  return static_cast<int>(std::min(r, planets - r));
}

int phasing_residue(int harmonic, int teeth, int planets) {
  return folded_residue(static_cast<long>(harmonic) * teeth, planets);
}

std::vector<int> type_residues(const std::string& mode_type, int planets) {
  if (mode_type == "rotational") return {0};
  if (mode_type == "translational") return {1};
  std::vector<int> out;
  if (mode_type == "planet")
    for (int r = 2; r <= planets / 2; ++r) out.push_back(r);
  return out;
}

std::string ExcitationOrder::label() const {
  return name + (kind == "mesh" ? " mesh x" : " rotation x") + std::to_string(harmonic);
}

bool ExcitationOrder::can_excite(const std::string& mode_type) const {
  return excitable_types.empty() || std::find(excitable_types.begin(), excitable_types.end(),
                                              mode_type) != excitable_types.end();
}

std::vector<ExcitationOrder> excitation_orders(const GearSystem& system, int mesh_harmonics) {
  const Model& model = system.model();
  std::vector<ExcitationOrder> out;
  if (!system.has_kinematics()) return out;
  auto ratio = [&](int body) {  // body speed per input speed
    const int d = system.rotation_dof(body);
    return d >= 0 ? system.kinematics()(d) : 0.0;
  };

  // Mesh orders: tooth passing of gear a relative to the carrier of a planet mesh [Hz / rpm].
  struct Group {
    double hz_per_rpm;
    int stage;
    std::vector<std::string> sources;
  };
  std::vector<Group> meshes;
  for (const GearMesh& m : model.meshes) {
    const int z = model.bodies[m.body_a].teeth;
    double rel = ratio(m.body_a);
    if (m.stage >= 0) rel -= ratio(model.stages[m.stage].carrier);
    const double f = z * std::abs(rel) / 60;
    if (!(f > 0)) continue;
    auto g = std::find_if(meshes.begin(), meshes.end(), [&](const Group& x) {
      return x.stage == m.stage && same(x.hz_per_rpm, f);
    });
    if (g == meshes.end()) g = meshes.insert(meshes.end(), Group{f, m.stage, {}});
    g->sources.push_back(m.name);
  }
  std::sort(meshes.begin(), meshes.end(),
            [](const Group& a, const Group& b) { return a.hz_per_rpm < b.hz_per_rpm; });
  for (const Group& g : meshes)
    for (int l = 1; l <= mesh_harmonics; ++l) {
      ExcitationOrder o;
      o.name = g.stage >= 0 && g.sources.size() > 1 ? model.stages[g.stage].name + " planet"
                                                    : g.sources.front();
      if (g.stage < 0 && g.sources.size() > 1)
        o.name += " (+" + std::to_string(g.sources.size() - 1) + ")";
      o.kind = "mesh";
      o.harmonic = l;
      o.hz_per_rpm = g.hz_per_rpm;
      o.sources = g.sources;
      o.stage = g.stage;
      if (g.stage >= 0) o.residue = stage_residue(model, model.stages[g.stage], l);
      o.excitable_types = phasing_rule(o.residue);
      out.push_back(o);
    }

  // Rotations: bodies turning at the same speed are one shaft, named after its carrier or its
  // first gear; planets (which spin about moving axes) are left out.
  std::vector<ExcitationOrder> rotations;
  std::vector<int> rep;  // representative body per rotation order
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    const double f = std::abs(ratio(static_cast<int>(b))) / 60;
    if (body.planet_index >= 0 || !(f > 1e-12)) continue;
    std::size_t k = 0;
    while (k < rotations.size() && !same(rotations[k].hz_per_rpm, f)) ++k;
    if (k == rotations.size()) {
      ExcitationOrder o;
      o.kind = "rotation";
      o.hz_per_rpm = f;
      rotations.push_back(o);
      rep.push_back(static_cast<int>(b));
    }
    rotations[k].sources.push_back(body.name);
    const Body& r = model.bodies[rep[k]];
    const bool better = (body.role == BodyRole::Carrier && r.role != BodyRole::Carrier) ||
                        (r.role != BodyRole::Carrier && r.teeth == 0 && body.teeth > 0);
    if (better) rep[k] = static_cast<int>(b);
  }
  for (std::size_t k = 0; k < rotations.size(); ++k) rotations[k].name = model.bodies[rep[k]].name;
  std::sort(rotations.begin(), rotations.end(),
            [](const auto& a, const auto& b) { return a.hz_per_rpm < b.hz_per_rpm; });
  out.insert(out.end(), rotations.begin(), rotations.end());
  return out;
}

std::vector<NearResonance> near_resonances(const std::vector<ModeGroup>& modes,
                                           const std::vector<ExcitationOrder>& orders,
                                           double input_rpm, double tolerance) {
  std::vector<NearResonance> out;
  for (const ExcitationOrder& o : orders) {
    if (o.kind != "mesh") continue;
    const double fe = o.frequency_hz(input_rpm);
    if (!(fe > 0)) continue;
    for (const ModeGroup& g : modes) {
      if (!(g.frequency_hz > 0)) continue;
      const double sep = (g.frequency_hz - fe) / fe;
      if (std::abs(sep) <= tolerance) out.push_back({&g, &o, fe, sep});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const NearResonance& a, const NearResonance& b) {
    return std::abs(a.separation) < std::abs(b.separation);
  });
  return out;
}

}  // namespace hygear
