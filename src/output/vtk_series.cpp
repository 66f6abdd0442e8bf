// VtkSeries: see vtk_series.hpp and doc/paraview.md. Decisions that callers may rely on:
// - cells: vtkPolyData numbers lines, then polygons, then strips: the M mesh lines, the S shaft
//   polylines, per body its bottom and top faces, then per body its side (one triangle strip);
//   the cell arrays kind / body_id / mesh_id / shaft_id / face / name say which is which;
// - points: 2 per mesh, one per shaft node, then per body its outline at z - b/2 and z + b/2;
// - an internal gear's radii may come in either order: its tips are on the smaller circle;
// - the constructor creates the folder and writes an empty (valid) .pvd at once;
// - write() requires strictly increasing, finite times (a .pvd with repeated times confuses
//   ParaView's time handling); states and forces are written as they are, NaN included;
// - the bodies' file is serialised by VTK once and rewritten in place (vtk_file_image.hpp):
//   Float32 points and vectors (7 significant digits: the CSV tables hold full precision),
//   Float64 mesh forces and time;
// - a step's .vtp is written in place (write_series_step: the .pvd lists it only afterwards),
//   its rings' .vtu and its .vtm through <name>.part + rename; nothing is fsync'ed.
#include "output/vtk_series.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSignedCharArray.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/errors.hpp"
#include "output/atomic_file.hpp"
#include "output/pvd_collection.hpp"
#include "output/vtk_file_image.hpp"
#include "output/vtk_outline.hpp"

namespace hygear::output {

namespace fs = std::filesystem;

namespace {

vtkNew<vtkDoubleArray> vec3_array(const char* name, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(n);
  return a;
}

vtkNew<vtkIntArray> int_array(const char* name) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  return a;
}

/// The rings' writer settings, chosen by measurement (doc/performance.md, "VTK output"): raw
/// binary appended data, LZ4-compressed (6x smaller than none and faster to write than it; zlib
/// is 15x slower), serialised in memory (VTK's file mode writes in many small seeks and writes).
void configure(vtkXMLWriter* w) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToLZ4();
  w->SetHeaderTypeToUInt64();
  w->WriteToOutputStringOn();
}

/// Writes w's input to path through path.part + rename (atomic_file.hpp).
void write_file(vtkXMLWriter* w, const fs::path& path) {
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw OutputError("VTK output: " + std::string(w->GetClassName()) + " failed for " +
                      path.string());
  write_text_atomic(path.string(), w->GetOutputString());
}

}  // namespace

struct VtkSeries::Impl {
  fs::path dir;
  std::string basename;
  std::vector<BodyShape> bodies;
  std::vector<MeshLink> meshes;
  std::vector<ShaftPath> shafts;
  std::vector<RingShape> rings;
  double scale = 1.0;
  std::vector<std::vector<Eigen::Vector2d>> outlines;  // per body, in the body frame
  std::vector<vtkIdType> body_first;                   // first point of each body
  std::vector<std::array<vtkIdType, 3>> body_cells;    // per body: bottom, top, side
  vtkIdType shaft_first = 0;                           // first shaft point
  std::unique_ptr<PvdCollection> pvd;
  int steps = 0;
  double last_time = 0;

  // The scene, built and serialised once; a step rewrites the changing arrays' bytes in the
  // image from these buffers (per point: x, displacement; per cell: rotation, velocity, force,
  // mesh force).
  VtkFileImage image;
  VtkFileImage::Span x_span, disp_span, rot_span, vel_span, force_span, mesh_force_span, time_span;
  std::vector<float> x, disp, rot, vel, force;
  std::vector<double> mesh_force;

  void build();
  void update(double time, const std::vector<BodyState>& st, const std::vector<MeshValues>& mv);
  vtkNew<vtkUnstructuredGrid> build_ring(double time, const RingShape& shape,
                                         const RingState& st) const;
};

namespace {

void validate(const std::vector<BodyShape>& bodies, const std::vector<MeshLink>& meshes,
              const std::vector<ShaftPath>& shafts, const std::vector<RingShape>& rings) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyShape& b = bodies[i];
    const std::string what = "VTK output: body " + std::to_string(i) + " '" + b.name + "': ";
    if (!b.centre.allFinite()) throw std::invalid_argument(what + "centre is not finite");
    if (!(std::isfinite(b.outer_radius) && b.outer_radius > 0))
      throw std::invalid_argument(what + "outer_radius must be > 0");
    if (!(std::isfinite(b.inner_radius) && b.inner_radius >= 0))
      throw std::invalid_argument(what + "inner_radius must be >= 0");
    if (b.teeth < 0) throw std::invalid_argument(what + "teeth must be >= 0");
    if (b.teeth > 0 && b.inner_radius > 0 && b.inner_radius == b.outer_radius)
      throw std::invalid_argument(what + "tip and root radius are equal");
    if (!(std::isfinite(b.face_width) && b.face_width >= 0))
      throw std::invalid_argument(what + "face_width must be >= 0");
  }
  const int nb = static_cast<int>(bodies.size());
  auto valid_body = [nb](int b) { return b >= 0 && b < nb; };
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const MeshLink& l = meshes[i];
    const std::string what = "VTK output: mesh " + std::to_string(i) + " '" + l.name + "': ";
    if (!valid_body(l.body_a) || !valid_body(l.body_b))
      throw std::invalid_argument(what + "body index out of range [0, " + std::to_string(nb) + ")");
    if (l.body_a == l.body_b) throw std::invalid_argument(what + "links a body to itself");
    if (!(std::isfinite(l.pitch_radius_a) && l.pitch_radius_a >= 0 && std::isfinite(l.length) &&
          l.length >= 0))
      throw std::invalid_argument(what + "pitch_radius_a and length must be finite and >= 0");
  }
  for (const ShaftPath& s : shafts) {
    bool ok = s.bodies.size() >= 2;
    for (const int b : s.bodies) ok &= valid_body(b);
    if (!ok)
      throw std::invalid_argument("VTK output: shaft '" + s.name +
                                  "' needs two or more valid body indices");
  }
  for (const RingShape& r : rings) {
    bool valid = r.points.size() >= 3 && !r.cells.empty();
    for (const std::vector<int>& c : r.cells) {
      valid &= c.size() == 4 || c.size() == 8;
      for (const int p : c) valid &= p >= 0 && p < static_cast<int>(r.points.size());
    }
    if (!valid)
      throw std::invalid_argument("VTK output: ring '" + r.name +
                                  "' has an invalid shape (points, quadrangles or hexahedra)");
  }
}

double thickness(const BodyShape& b) {
  return b.face_width > 0 ? b.face_width : kDefaultThickness * b.outer_radius;
}

}  // namespace

VtkSeries::VtkSeries(std::string dir, std::string basename, std::vector<BodyShape> bodies,
                     std::vector<MeshLink> meshes, double displacement_scale,
                     std::vector<RingShape> rings, std::vector<ShaftPath> shafts)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (dir.empty()) dir = ".";
  if (basename.empty() || basename.find('/') != std::string::npos || basename == "." ||
      basename == "..")
    throw std::invalid_argument("VTK output: basename must be a plain file name, got '" + basename +
                                "'");
  if (!std::isfinite(displacement_scale) || displacement_scale < 0)
    throw std::invalid_argument("VTK output: displacement_scale must be finite and >= 0");
  validate(bodies, meshes, shafts, rings);
  m.dir = dir;
  m.basename = std::move(basename);
  m.bodies = std::move(bodies);
  m.meshes = std::move(meshes);
  m.shafts = std::move(shafts);
  m.rings = std::move(rings);
  m.scale = displacement_scale;
  for (const BodyShape& b : m.bodies) m.outlines.push_back(body_outline(b));
  m.build();

  std::error_code ec;
  fs::create_directories(m.dir, ec);
  if (ec || !fs::is_directory(m.dir))
    throw OutputError("VTK output: cannot create directory " + m.dir.string() +
                      (ec ? ": " + ec.message() : std::string()));
  // An empty, valid collection at once: an unwritable folder fails here.
  m.pvd = std::make_unique<PvdCollection>((m.dir / (m.basename + ".pvd")).string());
}

VtkSeries::~VtkSeries() = default;

int VtkSeries::steps_written() const {
  return impl_->steps;
}

const std::string& VtkSeries::pvd_path() const {
  return impl_->pvd->path();
}

void VtkSeries::Impl::build() {
  const vtkIdType nm = static_cast<vtkIdType>(meshes.size());
  vtkIdType n_pts = 2 * nm;
  shaft_first = n_pts;
  for (const ShaftPath& s : shafts) n_pts += static_cast<vtkIdType>(s.bodies.size());
  for (const auto& o : outlines) {
    body_first.push_back(n_pts);
    n_pts += 2 * static_cast<vtkIdType>(o.size());
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n_pts);
  auto float3 = [](const char* name, vtkIdType n) {
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
    a->Fill(0.0);
    return a;
  };
  points->GetData()->Fill(0.0);

  // Cells and their constant arrays, in vtkPolyData's order: lines (meshes, shafts), polygons.
  vtkNew<vtkCellArray> lines, polys, strips;
  for (vtkCellArray* c : {lines.Get(), polys.Get(), strips.Get()}) c->Use32BitStorage();
  vtkNew<vtkSignedCharArray> kind, face;
  kind->SetName("kind");
  face->SetName("face");
  auto body_id = int_array("body_id"), mesh_id = int_array("mesh_id"),
       shaft_id = int_array("shaft_id");
  vtkNew<vtkStringArray> name;
  name->SetName("name");
  auto add_cell = [&](int k, int b, int m, int s, int f, const std::string& label) {
    kind->InsertNextValue(static_cast<signed char>(k)), body_id->InsertNextValue(b);
    mesh_id->InsertNextValue(m), shaft_id->InsertNextValue(s);
    face->InsertNextValue(static_cast<signed char>(f)), name->InsertNextValue(label);
  };
  for (vtkIdType k = 0; k < nm; ++k) {
    const vtkIdType ids[2] = {2 * k, 2 * k + 1};
    lines->InsertNextCell(2, ids);
    add_cell(1, -1, static_cast<int>(k), -1, 0, meshes[k].name);
  }
  vtkIdType next = shaft_first;
  for (std::size_t s = 0; s < shafts.size(); ++s) {
    std::vector<vtkIdType> ids;
    for (std::size_t j = 0; j < shafts[s].bodies.size(); ++j) ids.push_back(next++);
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    add_cell(2, -1, -1, static_cast<int>(s), 0, shafts[s].name);
  }
  // Per body: its two faces among the polygons, its side among the strips.
  std::vector<std::vector<std::vector<long long>>> extruded;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    extruded.push_back(extrusion_cells(static_cast<long long>(outlines[b].size()), body_first[b]));
  auto insert = [](vtkCellArray* to, const std::vector<long long>& cell) {
    const std::vector<vtkIdType> ids(cell.begin(), cell.end());
    to->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  };
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    insert(polys, extruded[b][0]), add_cell(0, static_cast<int>(b), -1, -1, -1, bodies[b].name);
    insert(polys, extruded[b][1]), add_cell(0, static_cast<int>(b), -1, -1, 1, bodies[b].name);
  }
  for (std::size_t b = 0; b < bodies.size(); ++b)
    insert(strips, extruded[b][2]), add_cell(0, static_cast<int>(b), -1, -1, 0, bodies[b].name);
  const vtkIdType n_lines = nm + static_cast<vtkIdType>(shafts.size());
  const vtkIdType n_bodies = static_cast<vtkIdType>(bodies.size());
  const vtkIdType n_cells = n_lines + 3 * n_bodies;
  for (vtkIdType b = 0; b < n_bodies; ++b)
    body_cells.push_back({n_lines + 2 * b, n_lines + 2 * b + 1, n_lines + 2 * n_bodies + b});
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->SetPolys(polys);
  pd->SetStrips(strips);
  vtkNew<vtkDoubleArray> mforce;
  mforce->SetName("mesh_force_N");
  mforce->SetNumberOfTuples(n_cells);
  mforce->Fill(0.0);
  auto rot_a = float3("rotation_rad", n_cells), vel_a = float3("velocity_m_per_s", n_cells),
       force_a = float3("force_N", n_cells);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
           kind, body_id, mesh_id, shaft_id, face, name, mforce, rot_a, vel_a, force_a})
    pd->GetCellData()->AddArray(a);
  pd->GetPointData()->AddArray(float3("displacement_m", n_pts));

  vtkNew<vtkDoubleArray> time_value;
  time_value->SetName("TimeValue");  // VTK's name for a data set's time [s]
  time_value->InsertNextValue(0.0);
  vtkNew<vtkDoubleArray> sc;
  sc->SetName("displacement_scale");
  sc->InsertNextValue(scale);
  vtkNew<vtkStringArray> bnames, mnames, snames;
  bnames->SetName("body_names");
  mnames->SetName("mesh_names");
  snames->SetName("shaft_names");
  vtkNew<vtkDoubleArray> fw;
  fw->SetName("face_width_m");
  for (const BodyShape& b : bodies) {
    bnames->InsertNextValue(b.name);
    fw->InsertNextValue(thickness(b));
  }
  for (const MeshLink& l : meshes) mnames->InsertNextValue(l.name);
  for (const ShaftPath& s : shafts) snames->InsertNextValue(s.name);
  vtkFieldData* fd = pd->GetFieldData();
  for (vtkAbstractArray* a :
       std::initializer_list<vtkAbstractArray*>{time_value, sc, bnames, mnames, snames, fw})
    fd->AddArray(a);

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(pd);
  vtk_image_settings(writer);
  image = VtkFileImage(writer);
  const std::size_t p3 = 3 * static_cast<std::size_t>(n_pts),
                    c3 = 3 * static_cast<std::size_t>(n_cells);
  x.assign(p3, 0.f), disp.assign(p3, 0.f);
  rot.assign(c3, 0.f), vel.assign(c3, 0.f), force.assign(c3, 0.f);
  mesh_force.assign(static_cast<std::size_t>(n_cells), 0.0);
  x_span = image.span("Points", "Float32", p3 * sizeof(float));
  disp_span = image.span("displacement_m", "Float32", p3 * sizeof(float));
  rot_span = image.span("rotation_rad", "Float32", c3 * sizeof(float));
  vel_span = image.span("velocity_m_per_s", "Float32", c3 * sizeof(float));
  force_span = image.span("force_N", "Float32", c3 * sizeof(float));
  mesh_force_span = image.span("mesh_force_N", "Float64", mesh_force.size() * sizeof(double));
  time_span = image.span("TimeValue", "Float64", sizeof(double));
}

void VtkSeries::Impl::update(double time, const std::vector<BodyState>& st,
                             const std::vector<MeshValues>& mv) {
  auto put3 = [](std::vector<float>& to, std::size_t i, const Vec3& v) {
    for (int k = 0; k < 3; ++k) to[3 * i + k] = static_cast<float>(v[k]);
  };
  auto put = [&](vtkIdType p, const Vec3& at, const BodyState& s) {
    put3(x, static_cast<std::size_t>(p), at);
    put3(disp, static_cast<std::size_t>(p), s.displacement);
  };
  auto nominal = [&](std::size_t b) -> Vec3 { return bodies[b].centre + st[b].centre_offset; };
  auto placed = [&](std::size_t b) -> Vec3 { return nominal(b) + scale * st[b].displacement; };

  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const MeshLink& l = meshes[k];
    const Vec3 ca = placed(l.body_a);
    Vec3 e = nominal(l.body_b) - nominal(l.body_a);  // line of centres, in the gear plane
    e.z() = 0;
    const double dist = e.norm();
    const Vec3 pitch = dist > 0 && l.pitch_radius_a > 0 ? Vec3(ca + l.pitch_radius_a / dist * e)
                                                        : Vec3(0.5 * (ca + placed(l.body_b)));
    const double len = l.length > 0 ? l.length
                                    : 0.25 * std::min(bodies[l.body_a].outer_radius,
                                                      bodies[l.body_b].outer_radius);
    const Vec3 half = 0.5 * len * mv[k].normal;
    put(2 * k, Vec3(pitch - half), st[l.body_a]);  // a's side: n points from a into b
    put(2 * k + 1, Vec3(pitch + half), st[l.body_b]);
    mesh_force[k] = mv[k].force;
  }
  vtkIdType p = shaft_first;
  for (const ShaftPath& s : shafts)
    for (const int b : s.bodies) put(p++, placed(b), st[b]);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Vec3 c = placed(b);
    const double angle = st[b].nominal_angle + scale * st[b].rotation.z();
    const double ca = std::cos(angle), sa = std::sin(angle), half = 0.5 * thickness(bodies[b]);
    const auto& o = outlines[b];
    const vtkIdType n = static_cast<vtkIdType>(o.size());
    for (vtkIdType i = 0; i < n; ++i) {
      const Vec3 q(ca * o[i].x() - sa * o[i].y(), sa * o[i].x() + ca * o[i].y(), 0);
      put(body_first[b] + i, Vec3(c + q - half * Vec3::UnitZ()), st[b]);
      put(body_first[b] + n + i, Vec3(c + q + half * Vec3::UnitZ()), st[b]);
    }
    for (const vtkIdType cell : body_cells[b]) {
      const auto i = static_cast<std::size_t>(cell);
      put3(rot, i, st[b].rotation), put3(vel, i, st[b].velocity), put3(force, i, st[b].force);
    }
  }
  image.set(x_span, x.data()), image.set(disp_span, disp.data());
  image.set(rot_span, rot.data()), image.set(vel_span, vel.data());
  image.set(force_span, force.data()), image.set(mesh_force_span, mesh_force.data());
  image.set(time_span, &time);
}

vtkNew<vtkUnstructuredGrid> VtkSeries::Impl::build_ring(double time, const RingShape& shape,
                                                        const RingState& st) const {
  const vtkIdType n = static_cast<vtkIdType>(shape.points.size());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  auto d = vec3_array("displacement_m", n);
  for (vtkIdType j = 0; j < n; ++j) {
    const Vec3 x = shape.points[j] + scale * st.displacement[j];
    pts->SetPoint(j, x.data());
    d->SetTypedTuple(j, st.displacement[j].data());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  grid->Allocate(static_cast<vtkIdType>(shape.cells.size()));
  for (const std::vector<int>& c : shape.cells) {  // gmsh's hexahedron order is VTK's
    vtkIdType ids[8];
    for (std::size_t i = 0; i < c.size(); ++i) ids[i] = c[i];
    grid->InsertNextCell(c.size() == 8 ? VTK_HEXAHEDRON : VTK_QUAD,
                         static_cast<vtkIdType>(c.size()), ids);
  }
  grid->GetPointData()->AddArray(d);
  for (const PointVectors& v : st.point_vectors) {
    auto a = vec3_array(v.name.c_str(), n);
    for (vtkIdType j = 0; j < n; ++j) a->SetTypedTuple(j, v.values[j].data());
    grid->GetPointData()->AddArray(a);
  }
  for (const CellValues& v : st.cell_values) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(v.name.c_str());
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.values.size()));
    for (std::size_t e = 0; e < v.values.size(); ++e) a->SetValue(e, v.values[e]);
    grid->GetCellData()->AddArray(a);
  }
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->InsertNextValue(time);
  grid->GetFieldData()->AddArray(t);
  return grid;
}

void VtkSeries::write(double time, const std::vector<BodyState>& bodies,
                      const std::vector<MeshValues>& meshes, const std::vector<RingState>& rings) {
  Impl& m = *impl_;
  if (bodies.size() != m.bodies.size())
    throw std::invalid_argument("VTK output: " + std::to_string(bodies.size()) +
                                " body states for " + std::to_string(m.bodies.size()) + " bodies");
  if (meshes.size() != m.meshes.size())
    throw std::invalid_argument("VTK output: " + std::to_string(meshes.size()) +
                                " mesh states for " + std::to_string(m.meshes.size()) + " meshes");
  if (rings.size() != m.rings.size())
    throw std::invalid_argument("VTK output: " + std::to_string(rings.size()) +
                                " ring states for " + std::to_string(m.rings.size()) + " rings");
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::size_t n = m.rings[r].points.size(), cells = m.rings[r].cells.size();
    const RingState& st = rings[r];
    bool fits = st.displacement.size() == n;
    for (const PointVectors& v : st.point_vectors) fits &= v.values.size() == n;
    for (const CellValues& v : st.cell_values) fits &= v.values.size() == cells;
    if (!fits)
      throw std::invalid_argument("VTK output: ring '" + m.rings[r].name +
                                  "': state sizes differ from its " + std::to_string(n) +
                                  " points and " + std::to_string(cells) + " cells");
  }
  if (!std::isfinite(time)) throw std::invalid_argument("VTK output: time is not finite");
  if (m.steps > 0 && !(time > m.last_time))
    throw std::invalid_argument("VTK output: time " + number_text(time) +
                                " does not follow the previous step's " + number_text(m.last_time));

  m.update(time, bodies, meshes);
  char num[32];
  std::snprintf(num, sizeof num, "_%06d", m.steps);
  const std::string stem = m.basename + num;
  const std::string body_file = stem + ".vtp";
  write_series_step((m.dir / body_file).string(), m.image.text());
  std::string file = body_file;
  if (!m.rings.empty()) {  // the step's .vtm: bodies and every ring, written last
    std::string vtm =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <vtkMultiBlockDataSet>\n"
        "    <DataSet index=\"0\" name=\"bodies\" file=\"" +
        xml_escape(body_file) + "\"/>\n";
    for (std::size_t r = 0; r < m.rings.size(); ++r) {
      const std::string ring_file = stem + "_ring" + std::to_string(r + 1) + ".vtu";
      vtkNew<vtkUnstructuredGrid> grid = m.build_ring(time, m.rings[r], rings[r]);
      vtkNew<vtkXMLUnstructuredGridWriter> w;
      w->SetInputData(grid);
      configure(w);
      write_file(w, m.dir / ring_file);
      vtm += "    <DataSet index=\"" + std::to_string(r + 1) + "\" name=\"" +
             xml_escape(m.rings[r].name) + "\" file=\"" + xml_escape(ring_file) + "\"/>\n";
    }
    vtm += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
    file = stem + ".vtm";
    write_text_atomic((m.dir / file).string(), vtm);
  }
  m.pvd->add(time, file);
  m.steps += 1;
  m.last_time = time;
}

}  // namespace hygear::output
