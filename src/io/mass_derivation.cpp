// Mass properties of gear blanks the case left out, and the final per-body checks.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "geometry/blank.hpp"
#include "io/case_builder.hpp"

namespace hygear::io {

namespace {
// Default ring rim beyond the tooth root: 3 normal modules (documented in doc/case-format.md).
constexpr double kRingRimModules = 3.0;

bool finite(const geometry::MassProperties& p) {
  return std::isfinite(p.mass) && std::isfinite(p.polar_inertia) &&
         std::isfinite(p.transverse_inertia);
}

/// The blank's mass properties m = rho pi (r_o^2 - r_i^2) b, J, I_t must be finite: an overflow
/// is blamed on model.density if a unit density gives finite values, else on the ring's outer
/// size if the body gave it, else on the tooth data (face width, module) of its stage or mesh.
void require_finite_blank(const CaseBuilder& b, const Body& body, const BodySpec& spec,
                          const geometry::MassProperties& mp, double r_in, double r_out) {
  if (finite(mp)) return;
  const GearBlank& g = *spec.blank;
  std::ostringstream what;
  what << std::setprecision(4) << "the mass properties derived for gear '" << body.name
       << "' are not finite (mass " << mp.mass << " kg, polar inertia " << mp.polar_inertia
       << " kg m^2; blank radii " << r_in << " to " << r_out << " m, face width " << g.face_width
       << " m, density " << b.density << " kg/m^3)";
  if (finite(geometry::hollow_cylinder(r_in, r_out, g.face_width, 1.0)))
    throw InputError(b.model.source_file, 0, "model.density", what.str() + ": density too large");
  if (g.internal && spec.outer_diameter > 0)
    spec.where->fail("outer_diameter", what.str() + ": outer diameter too large");
  if (g.internal && spec.rim_thickness > 0)
    spec.where->fail("rim_thickness", what.str() + ": rim thickness too large");
  const std::string fix =
      ": the face width or normal module of its tooth data is too large (or give mass and "
      "inertia)";
  if (spec.where) spec.where->fail("mass", what.str() + fix);
  throw InputError(b.model.source_file, 0, "bodies." + body.name + ".mass", what.str() + fix);
}

}  // namespace

void derive_mass_properties(CaseBuilder& b) {
  Model& model = b.model;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    Body& body = model.bodies[i];
    BodySpec& spec = b.specs[i];
    if (body.fixed) continue;
    const bool need = !spec.mass_given || !spec.inertia_given ||
                      (model.dof_set == DofSet::Full && !spec.transverse_given);
    if (need && spec.blank) {
      const GearBlank& g = *spec.blank;
      geometry::MassProperties mp;
      try {
        if (g.internal) {
          const double r_in = g.reference_radius;
          const double r_out =
              spec.outer_diameter > 0
                  ? spec.outer_diameter / 2
                  : r_in + g.normal_module * 1.25 +
                        (spec.rim_thickness > 0 ? spec.rim_thickness
                                                : kRingRimModules * g.normal_module);
          mp = geometry::hollow_cylinder(r_in, r_out, g.face_width, b.density);
          require_finite_blank(b, body, spec, mp, r_in, r_out);
        } else {
          const double r_bore = spec.bore_diameter / 2;
          if (r_bore >= g.reference_radius)
            spec.where->fail("bore_diameter", "bore is larger than the gear's pitch circle");
          mp = geometry::hollow_cylinder(r_bore, g.reference_radius, g.face_width, b.density);
          require_finite_blank(b, body, spec, mp, r_bore, g.reference_radius);
        }
      } catch (const std::invalid_argument& e) {
        if (spec.where) spec.where->fail(g.internal ? "outer_diameter" : "bore_diameter", e.what());
        throw InputError(model.source_file, 0, "bodies." + body.name, e.what());
      }
      if (!spec.mass_given) body.mass = mp.mass, body.derived.push_back("mass");
      if (!spec.inertia_given)
        body.polar_inertia = mp.polar_inertia, body.derived.push_back("inertia");
      if (!spec.transverse_given)
        body.transverse_inertia = mp.transverse_inertia,
        body.derived.push_back("transverse_inertia");
    }
    // A shaft node's mass is the beam's (and any added); the housing's is its superelement's.
    if (body.role == BodyRole::ShaftNode || body.role == BodyRole::Housing) continue;
    auto fail = [&](const std::string& key, const std::string& what) {
      if (spec.where) spec.where->fail(key, what);
      throw InputError(model.source_file, 0, "bodies." + body.name + "." + key, what);
    };
    // An FE ring carries the body's in-plane motion: its lumped axes are z and the tilts only.
    // A 3-D solid rim carries all six.
    const int ring = model.flexible_ring_of(static_cast<int>(i));
    const bool fe_ring = ring >= 0, solid_3d = fe_ring && model.flexible_rings[ring].is_3d();
    if (body.mass <= 0 && !(fe_ring && (model.dof_set == DofSet::Planar || solid_3d)))
      fail("mass", "missing; expected a positive mass [kg] (or tooth data to derive it)");
    if (body.polar_inertia <= 0 && !fe_ring)
      fail("inertia", "missing; expected a positive polar inertia [kg m^2] (or tooth data)");
    if (model.dof_set == DofSet::Full && body.transverse_inertia <= 0) {
      // A thin disc: I_t = J / 2 (stated in doc/case-format.md).
      body.transverse_inertia = body.polar_inertia / 2;
      body.derived.push_back("transverse_inertia");
    }
  }
}

}  // namespace hygear::io
