// flexible_rings: FE rims for ring bodies (issue 10), used when model.ring is "fe". Geometry
// defaults come from the planetary stage whose ring the body is (tooth data, face width).
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "core/log.hpp"
#include "io/case_builder.hpp"
#include "io/gmsh_reader.hpp"

namespace hygear::io {

namespace {

// The stage whose ring is `body`, or -1.
int stage_of_ring(const Model& model, int body) {
  for (std::size_t s = 0; s < model.stages.size(); ++s)
    if (model.stages[s].ring == body) return static_cast<int>(s);
  return -1;
}

// Smallest element count >= 144 sharing no factor with the ring's teeth (so that element
// crossings and tooth passes do not line up), or 144 without teeth.
int default_elements(int teeth) {
  int n = 144;
  while (teeth > 0 && std::gcd(n, teeth) != 1) ++n;
  return n;
}

void read_section(YamlMap& m, const CaseBuilder& b, int body, double face_width, double density,
                  FlexibleRing& ring, double& outer_radius) {
  RingSection& s = ring.mesh.section;
  const std::optional<GearBlank>& blank = b.specs[body].blank;
  s.youngs_modulus = m.number("youngs_modulus", 2.06e11, Sign::Positive, "Pa");
  s.poisson_ratio = m.bounded("poisson_ratio", 0.3, 0.0, 0.499, "-");
  s.density = m.number("density", density, Sign::Positive, "kg/m^3");
  s.shear = m.boolean("shear", true);
  s.rotary_inertia = m.boolean("rotary_inertia", true);
  if (auto sec = m.map("section")) {  // a solid circular section (e.g. the NAFEMS ring)
    const double d = sec->required_number("diameter", Sign::Positive, "m");
    sec->done();
    s.area = kPi * d * d / 4, s.inertia = kPi * std::pow(d, 4) / 64, s.extreme_fibre = d / 2;
    s.shear_factor = cowper_circle(s.poisson_ratio);
    ring.mesh.radius = m.required_number("radius", Sign::Positive, "m");
    outer_radius = ring.mesh.radius + d / 2;
    return;
  }
  // The rim below the tooth root: a rectangle rim_thickness (radial) x face width.
  const double t = m.required_number("rim_thickness", Sign::Positive, "m");
  double root = 0;
  if (blank) root = blank->reference_radius + 1.25 * blank->normal_module;
  root = m.number("root_radius", root, Sign::Positive, "m");
  if (!(root > 0) && !m.has("radius"))
    m.fail("root_radius", "give the ring's root radius (or the stage's teeth and module)");
  ring.mesh.radius = m.number("radius", root + t / 2, Sign::Positive, "m");
  const double w = m.number("face_width", face_width, Sign::Positive, "m");
  if (!(w > 0)) m.fail("face_width", "give the rim's face width (or the stage's face_width)");
  s.area = t * w, s.inertia = w * t * t * t / 12, s.extreme_fibre = t / 2;
  s.shear_factor = cowper_rectangle(s.poisson_ratio);
  outer_radius = ring.mesh.radius + t / 2;
  // The teeth as mass on the rim: half of the annulus between tip and root (2.25 m_n deep),
  // at its mean radius, per unit length of the neutral circle (theory §14).
  if (m.boolean("teeth_mass", blank.has_value()) && blank) {
    const double r_tip = blank->reference_radius - blank->normal_module;
    const double r_root = blank->reference_radius + 1.25 * blank->normal_module;
    const double mass = 0.5 * s.density * w * kPi * (r_root * r_root - r_tip * r_tip);
    const double arm = ring.mesh.radius - 0.5 * (r_tip + r_root);
    s.added_mass_per_length = mass / (2 * kPi * ring.mesh.radius);
    s.added_inertia_per_length = s.added_mass_per_length * arm * arm;
  }
  s.added_mass_per_length =
      m.number("added_mass_per_length", s.added_mass_per_length, Sign::NonNegative, "kg/m");
}

void read_supports(YamlMap& m, FlexibleRing& ring, double outer_radius) {
  // Axial springs hold a 3-D rim's z and tilts; the other rims leave those to the ring body.
  const bool solid_3d = ring.is_3d();
  auto axial = [&](YamlMap& map, const char* unit) {  // described for every rim, used by one
    const double k = map.number("axial", 0, Sign::NonNegative, unit);
    return solid_3d ? k : 0.0;
  };

  if (auto sp = m.map("supports")) {
    const int count = sp->integer("count", 0, 1, 100000);
    const double first = deg2rad(sp->number("first_angle_deg", 0, Sign::Any, "deg"));
    RingSupport s;
    s.radius = sp->number("radius", outer_radius, Sign::Positive, "m");
    s.k_radial = sp->required_number("radial", Sign::NonNegative, "N/m");
    s.k_tangential = sp->required_number("tangential", Sign::NonNegative, "N/m");
    s.k_axial = axial(*sp, "N/m");
    if (auto d = sp->map("damping")) {
      s.c_radial = d->number("radial", 0, Sign::NonNegative, "N s/m");
      s.c_tangential = d->number("tangential", 0, Sign::NonNegative, "N s/m");
      s.c_axial = axial(*d, "N s/m");
      d->done();
    }
    if (!(s.k_radial > 0) && !(s.k_tangential > 0))
      sp->fail("radial", "a support needs a radial or a tangential stiffness");
    for (int k = 0; k < count; ++k) {
      s.theta = first + 2 * kPi * k / count;
      ring.supports.push_back(s);
    }
    sp->done();
  }
  if (auto f = m.map("foundation")) {
    RingFoundation& fd = ring.foundation;
    fd.radius = f->number("radius", outer_radius, Sign::Positive, "m");
    fd.fixed = f->boolean("fixed", false);
    if (fd.fixed) {  // held: the penalty foundation in every direction
      for (const char* key : {"radial", "tangential", "axial"})
        if (f->present(key))
          f->fail(key, "the outer surface is fixed (fixed: true): give no foundation stiffness");
      const double E =
          ring.is_solid() ? ring.solid->youngs_modulus : ring.mesh.section.youngs_modulus;
      fd.k_radial = fd.k_tangential = kFixedFoundation * E;
      fd.k_axial = solid_3d ? kFixedFoundation * E : 0.0;
    } else {
      fd.k_radial = f->number("radial", 0, Sign::NonNegative, "N/m^2");
      fd.k_tangential = f->number("tangential", 0, Sign::NonNegative, "N/m^2");
      fd.k_axial = axial(*f, "N/m^2");
    }
    f->done();
  }
  if (solid_3d && ring.foundation.k_axial == 0 &&
      (ring.supports.empty() || !(ring.supports.front().k_axial > 0)))
    m.fail("supports",
           "a 3-D rim needs an axial stiffness (supports.axial [N/m] or "
           "foundation.axial [N/m^2]): nothing else holds its axial motion and tilts");
}

// A beam rim: its section, element count and options.
void read_beam_rim(YamlMap& m, const CaseBuilder& b, double face_width, FlexibleRing& ring,
                   double& outer_radius) {
  read_section(m, b, ring.body, face_width, b.density, ring, outer_radius);
  const int teeth = b.model.bodies[ring.body].teeth;
  ring.mesh.elements = m.integer("elements", default_elements(teeth), 3, 1000000);
  ring.mesh.first_node_angle = deg2rad(m.number("first_node_angle_deg", 0, Sign::Any, "deg"));
  if (teeth > 0 && (ring.mesh.elements % teeth == 0 || teeth % ring.mesh.elements == 0))
    log::warn(m.path() + ".elements: " + std::to_string(ring.mesh.elements) +
              " elements align with the ring's " + std::to_string(teeth) +
              " teeth: element crossings will beat with the tooth passes");
  ring.bubble = m.boolean("bubble", true);
  if (auto red = m.map("reduction")) {
    ring.retained_modes = red->integer("modes", 0, 0, 100000);
    ring.frequency_limit_hz = red->number("frequency_limit_hz", 0, Sign::NonNegative, "Hz");
    red->done();
  }
}

// A plane-stress (dimension 2) or 3-D solid (dimension 3) rim (key `mesh`, or `mesh_3d`): the
// toothed ring's gmsh mesh, its material and, in 2-D, its face width (a 3-D mesh has its own).
void read_solid_rim(YamlMap& m, const CaseBuilder& b, double face_width, int dimension,
                    FlexibleRing& ring, double& outer_radius) {
  auto rim = std::make_shared<SolidRim>();
  // A 3-D rim's mesh is `mesh_3d` when given (a case may carry both meshes), else `mesh`.
  const char* key = dimension == 3 && m.present("mesh_3d") ? "mesh_3d" : "mesh";
  std::filesystem::path file(m.required_text(key));
  m.text(dimension == 3 ? "mesh" : "mesh_3d", "");  // the other rim's, not used
  if (file.is_relative())
    file = (std::filesystem::path(b.model.source_file).parent_path() / file).lexically_normal();
  GmshRequirements req;
  req.dimension = dimension;
  req.groups = {{"rim", dimension}, {"flanks", dimension - 1}, {"outer", dimension - 1}};
  if (auto sp = m.map("supports"); sp && sp->has("count"))
    req.groups.push_back({"supports", dimension - 1});
  rim->mesh = read_gmsh(file.string(), req);
  rim->youngs_modulus = m.number("youngs_modulus", 2.06e11, Sign::Positive, "Pa");
  rim->poisson_ratio = m.bounded("poisson_ratio", 0.3, 0.0, 0.499, "-");
  rim->density = m.number("density", b.density, Sign::Positive, "kg/m^3");
  const bool width_given = m.present("face_width");
  rim->thickness = m.number("face_width", face_width, Sign::Positive, "m");
  if (!(rim->thickness > 0) && dimension == 2)
    m.fail("face_width", "give the rim's face width (or the stage's)");
  rim->cells = rim->mesh.group("rim")->cells;
  const CellType kind = dimension == 3 ? CellType::Hex8 : CellType::Quad4;
  for (const int c : rim->cells)
    if (rim->mesh.cells[c].type != kind)
      m.fail(key, file.string() + ": group 'rim': element " +
                      std::to_string(rim->mesh.cells[c].tag) + " is a " +
                      cell_name(rim->mesh.cells[c].type) +
                      (dimension == 3 ? "; 3-D rims are 8-node hexahedra"
                                      : "; plane-stress rims are 4-node quadrangles") +
                      " (meshes/make_ring_mesh.py)");
  const double given_width = rim->thickness;
  try {
    prepare_solid_rim(*rim);
  } catch (const std::invalid_argument& e) {
    m.fail(key, file.string() + ": " + e.what());
  }
  if (dimension == 3 && width_given && std::abs(given_width - rim->thickness) > 1e-6 * given_width)
    m.fail("face_width", "the 3-D mesh " + file.string() + " is " + std::to_string(rim->thickness) +
                             " m wide axially, not " + std::to_string(given_width) +
                             " m (leave face_width out)");
  const int teeth = b.model.bodies[ring.body].teeth;
  const int spaces = static_cast<int>(rim->flanks[0].size());
  if (teeth > 0 && spaces != teeth)
    m.fail(key, file.string() + ": the mesh has " + std::to_string(spaces) +
                    " tooth spaces, the ring gear " + std::to_string(teeth) + " teeth");
  outer_radius = rim->outer_radius;
  ring.solid = std::move(rim);
}

}  // namespace

void read_flexible_rings(YamlMap& root, CaseBuilder& b) {
  Model& model = b.model;
  std::vector<FlexibleRing> rings;
  std::vector<YamlMap> maps = root.maps("flexible_rings");
  for (YamlMap& m : maps) {
    FlexibleRing ring;
    ring.body = b.body(m, "body", m.required_text("body"));
    for (const FlexibleRing& other : rings)
      if (other.body == ring.body) m.fail("body", "the body has two flexible rings");
    const Body& body = model.bodies[ring.body];
    const int stage = stage_of_ring(model, ring.body);
    if (body.role != BodyRole::Ring && body.role != BodyRole::Other)
      m.fail("body", "'" + body.name + "' is a " + body_role_name(body.role) + ", not a ring gear");
    const std::optional<GearBlank>& blank = b.specs[ring.body].blank;
    double outer = 0;
    // rim: beam (the Timoshenko circle), plane_stress or solid (a 2-D or 3-D mesh); a block
    // may describe the beam and a mesh.
    const bool beam_given = m.present("rim_thickness") || m.present("section");
    const std::string kind = m.choice("rim", "beam", {"beam", "plane_stress", "solid"});
    const bool solid = kind != "beam";
    const std::string rim_name = kind == "solid" ? "3-D" : "plane-stress";
    const double face = blank ? blank->face_width : 0.0;
    if (solid) {
      if (beam_given) {  // checked, not used
        FlexibleRing unused = ring;
        double r = 0;
        read_beam_rim(m, b, face, unused, r);
        if (unused.reduced())
          log::warn(m.path() + ".reduction: a reduced ring is the beam rim's; the " + rim_name +
                    " rim runs unreduced");
      } else {
        for (const char* key :
             {"elements", "first_node_angle_deg", "shear", "rotary_inertia", "bubble", "teeth_mass",
              "added_mass_per_length", "reduction", "radius", "root_radius"})
          if (m.present(key))
            m.fail(key, "describes the beam rim (with rim_thickness or section); the " + rim_name +
                            " rim does not use it");
      }
      read_solid_rim(m, b, face, kind == "solid" ? 3 : 2, ring, outer);
    } else {
      read_beam_rim(m, b, face, ring, outer);
      m.text("mesh", ""), m.text("mesh_3d", "");  // the meshed alternatives, not used
    }
    read_supports(m, ring, outer);
    if (ring.foundation.fixed && !ring.is_solid() && ring.bubble) {
      // The bubble is the compliance of an element held at its ends only; a fixed outer
      // surface holds it all along.
      if (m.present("bubble"))
        log::warn(m.path() + ".bubble: not used with a fixed outer surface (foundation.fixed)");
      ring.bubble = false;
    }
    if (ring.is_solid()) try {
        support_node_sets(ring);  // every support finds nodes of the mesh's supports group
      } catch (const std::invalid_argument& e) {
        m.fail("supports", std::string(e.what()) + " in " + ring.solid->mesh.file);
      }
    m.done();
    if (stage < 0 && !model.meshes.empty())
      for (const GearMesh& gm : model.meshes)
        if (gm.body_a == ring.body || gm.body_b == ring.body)
          m.fail("body", "an FE ring meshes only as the ring of a planetary stage");
    rings.push_back(std::move(ring));
  }
  if (model.options.ring != RingModel::Fe) return;  // described, but the rigid ring is in use
  if (rings.empty())
    throw InputError(model.source_file, 0, "model.ring",
                     "'fe' needs a flexible_rings entry for the ring body (or use ring: rigid)");
  if (model.dof_set == DofSet::Torsional)
    throw InputError(model.source_file, 0, "model.dof_set",
                     "an FE ring moves in its plane: use dof_set planar, helical or full");
  model.flexible_rings = std::move(rings);
}

}  // namespace hygear::io
