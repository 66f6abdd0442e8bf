#include "io/case_reader.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "core/types.hpp"
#include "io/case_builder.hpp"
#include "io/input_checks.hpp"
#include "io/input_file.hpp"
#include "linsolve/sparse_solver.hpp"

namespace hygear::io {

namespace fs = std::filesystem;

namespace {

// The case file itself, or the case.yaml of a folder; the file's type is checked on reading.
std::string resolve_case_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path f = fs::path(path) / "case.yaml";
    if (!fs::exists(f, ec))
      throw InputError(path, 0, "", "folder has no case.yaml (give the case file itself?)");
    return f.string();
  }
  if (!fs::exists(path, ec)) throw InputError(path, 0, "", "no such case file or folder");
  return path;
}

void read_model_options(YamlMap& root, CaseBuilder& b) {
  Model& m = b.model;
  auto opts = root.map("model");
  if (!opts) return;
  const std::string set =
      opts->choice("dof_set", "helical", {"torsional", "planar", "helical", "full"});
  parse_dof_set(set, m.dof_set);
  m.options.carrier_frame_terms = opts->boolean("carrier_frame_terms", false);
  m.options.rayleigh_alpha = opts->number("rayleigh_alpha", 0, Sign::NonNegative, "1/s");
  m.options.rayleigh_beta = opts->number("rayleigh_beta", 0, Sign::NonNegative, "s");
  m.options.ring =
      opts->choice("ring", "rigid", {"rigid", "fe"}) == "fe" ? RingModel::Fe : RingModel::Rigid;
  b.density = opts->number("density", 7850, Sign::Positive, "kg/m^3");
  opts->done();
}

void read_analyses(YamlMap& root, AnalysisSettings& a, const Model& model) {
  auto an = root.map("analyses");
  if (!an) return;
  a.statics.requested = an->present("static");
  a.modal.requested = an->present("modal");
  if (auto st = an->map("static")) {
    a.statics.carrier_angle = deg2rad(st->number("carrier_angle_deg", 0, Sign::Any, "deg"));
    a.statics.revolution_steps = st->integer("revolution_steps", 72, 0, 100000);
    a.statics.revolutions = st->integer("revolutions", 1, 1, 1000);
    a.statics.contact_loss = st->boolean("contact_loss", true);
    a.statics.solver = st->choice("solver", "cholmod", linsolve::solver_names());
    st->done();
  }
  if (auto mo = an->map("modal")) {
    a.modal.count = mo->integer("count", 0, 0, 1000000);
    a.modal.method = mo->choice("method", "auto", {"auto", "dense", "shift-invert", "slepc"});
    if (a.modal.method == "slepc" && !HYGEAR_HAVE_SLEPC)
      mo->fail("method",
               "method slepc is not in this build (it needs SLEPc with PETSc, "
               "HYGEAR_WITH_PETSC); install libslepc-real3.18-dev (scripts/install-deps.sh) and "
               "rebuild");
    a.modal.solver = mo->choice("solver", "cholmod", linsolve::solver_names());
    check_modal_count(*mo, a.modal, model);
    mo->done();
  }
  a.transient.requested = an->present("transient");
  if (auto tr = an->map("transient")) {
    TransientSettings& t = a.transient;
    t.duration = tr->number("duration", 0, Sign::NonNegative, "s");
    t.revolutions = tr->number("revolutions", 1, Sign::Positive, "carrier revolutions");
    t.dt = tr->number("dt", 0, Sign::NonNegative, "s");
    t.steps_per_mesh_period = tr->integer("steps_per_mesh_period", 32, 4, 100000);
    t.integrator = tr->choice("integrator", "newmark", {"newmark", "hht", "generalized-alpha"});
    t.rho_inf = tr->bounded("rho_inf", 0.9, 0.0, 1.0, "-");
    check_integrator(*tr, t);
    t.solver = tr->choice("solver", "cholmod", linsolve::solver_names());
    t.strategy = tr->choice("strategy", "auto", {"auto", "dense", "refactor", "low-rank"});
    t.contact_loss = tr->boolean("contact_loss", true);
    t.initial = tr->choice("initial", "static", {"static", "rest", "sun-position"});
    if (auto sp = tr->map("sun_position")) {
      t.sun_x = sp->number("x", 0, Sign::Any, "m");
      t.sun_y = sp->number("y", 0, Sign::Any, "m");
      sp->done();
    }
    t.skip = tr->number("skip", 0, Sign::NonNegative, "s");
    t.output_stride = tr->integer("output_stride", 1, 1, 1000000);
    t.sample_rate_hz = tr->number("sample_rate_hz", 0, Sign::NonNegative, "Hz");
    t.quasi_static = tr->choice("quasi_static", "auto", {"auto", "on", "off"});
    if (t.sample_rate_hz > 0 && tr->has("output_stride"))
      tr->fail("sample_rate_hz", "give either sample_rate_hz or output_stride, not both");
    if (auto vtk = tr->map("vtk")) {
      t.vtk_stride = vtk->integer("stride", 10, 0, 1000000);
      t.vtk_scale = vtk->number("scale", 1.0, Sign::NonNegative, "-");  // 0: undeformed
      vtk->done();
    }
    t.duration_origin = tr->origin("duration");
    t.revolutions_origin = tr->origin("revolutions");
    t.dt_origin = tr->origin("dt");
    t.steps_origin = tr->origin("steps_per_mesh_period");
    t.skip_origin = tr->origin("skip");
    tr->done();
  }
  an->done();
}

}  // namespace

Case read_case(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string file = resolve_case_file(path);
  return read_case_text(read_input_file(file, "case file"), file, overrides);
}

Case read_case_text(const std::string& text, const std::string& file,
                    const std::vector<std::string>& overrides) {
  Case c;
  c.file = file;
  YAML::Node root_node = parse_yaml(text, c.file);
  auto source = std::make_shared<YamlSource>();
  source->file = c.file;
  source->overrides = apply_overrides(root_node, overrides);
  YamlMap root(root_node, source, "");

  CaseBuilder b;
  b.model.source_file = c.file;
  b.model.name = root.required_text("name");
  // The name is the default output folder results/<name>: it must stay inside results/.
  if (b.model.name.find('/') != std::string::npos || b.model.name == "." || b.model.name == "..")
    root.fail("name",
              "the case name is the output folder results/<name>: it must not contain "
              "'/' or be '.' or '..', got '" +
                  b.model.name + "'");
  b.model.description = root.text("description", "");
  read_model_options(root, b);
  read_bodies(root, b);
  read_planetary_stages(root, b);
  read_meshes(root, b);
  read_shafts(root, b);
  read_bearings(root, b);
  build_shaft_lines(b);
  read_housing(root, b);
  read_flexible_rings(root, b);
  read_loads(root, b);
  if (b.model.options.carrier_frame_terms &&
      (!b.model.loads.input || b.model.loads.input->speed_rpm <= 0))
    throw InputError(c.file, 0, "model.carrier_frame_terms",
                     "carrier-frame terms need the speed: give loads.input.speed_rpm");
  read_analyses(root, c.analyses, b.model);
  root.done();
  derive_mass_properties(b);
  if (b.model.bodies.empty()) root.fail_here("the case defines no bodies");
  c.model = std::move(b.model);
  return c;
}

}  // namespace hygear::io
