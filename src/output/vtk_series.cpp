// VtkSeries: see vtk_series.hpp and doc/paraview.md. Decisions that callers may rely on:
// - cells: vtkPolyData numbers lines before polygons, so cell k is mesh k and cell M + b is
//   body b (M meshes); the cell arrays kind / body_id / mesh_id say which is which;
// - an internal gear's radii may come in either order: its tips are on the smaller circle;
// - the constructor creates the folder and writes an empty (valid) .pvd at once;
// - write() requires strictly increasing, finite times (a .pvd with repeated times confuses
//   ParaView's time handling); states and forces are written as they are, NaN included;
// - every file goes through <name>.part + rename; nothing is fsync'ed.
#include "output/vtk_series.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/errors.hpp"
#include "output/atomic_file.hpp"

namespace hygear::output {

namespace fs = std::filesystem;

namespace {

constexpr int kDiscPoints = 48;
// Trapezoid tooth, as fractions of the angular pitch either side of the tooth centre line.
constexpr double kRootHalfWidth = 0.30;
constexpr double kTipHalfWidth = 0.15;
constexpr double kSlitHalfWidth = 1e-3;  // internal gears' keyhole slit, fraction of the pitch

bool finite(const Vec3& v) {
  return v.allFinite();
}

/// Shortest decimal text that reads back to the same double (locale-independent).
std::string number_text(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// Outline of one body in its own frame (x, y about its centre, before the rotation). A gear
/// is 4 points per tooth (root, tip, tip, root), counter-clockwise; an internal gear's teeth
/// point inwards and the outline is a keyhole polygon: the rim circle counter-clockwise, a
/// bridge in to the tooth outline, the tooth outline clockwise (the hole) and back out, so
/// the body stays one simple polygon cell that triangulates into the ring.
std::vector<Eigen::Vector2d> body_outline(const BodyShape& s) {
  std::vector<Eigen::Vector2d> pts;
  auto polar = [](double r, double a) { return Eigen::Vector2d(r * std::cos(a), r * std::sin(a)); };
  if (s.teeth <= 0 || s.inner_radius <= 0) {
    pts.reserve(kDiscPoints);
    for (int j = 0; j < kDiscPoints; ++j)
      pts.push_back(polar(s.outer_radius, 2 * kPi * j / kDiscPoints));
    return pts;
  }
  const double r_small = std::min(s.outer_radius, s.inner_radius);
  const double r_large = std::max(s.outer_radius, s.inner_radius);
  const double r_tip = s.internal ? r_small : r_large;
  const double r_root = s.internal ? r_large : r_small;
  const double pitch = 2 * kPi / s.teeth;
  std::vector<Eigen::Vector2d> teeth;
  teeth.reserve(4 * static_cast<std::size_t>(s.teeth));
  for (int k = 0; k < s.teeth; ++k) {
    const double c = k * pitch;
    teeth.push_back(polar(r_root, c - kRootHalfWidth * pitch));
    teeth.push_back(polar(r_tip, c - kTipHalfWidth * pitch));
    teeth.push_back(polar(r_tip, c + kTipHalfWidth * pitch));
    teeth.push_back(polar(r_root, c + kRootHalfWidth * pitch));
  }
  if (!s.internal) return teeth;

  // Rim: 1.5 tooth heights (at least 2 % of the root radius) outside the root circle, so that
  // its chords stay clear of the root points.
  const double r_rim = r_root + std::max(1.5 * (r_root - r_tip), 0.02 * r_root);
  const int n_rim = std::max(kDiscPoints, s.teeth);
  // The keyhole's slit runs radially through the middle of the root land between the last
  // tooth and tooth 0 (angle beta). It is a hair wide (2 delta) rather than of zero width:
  // vtkPolygon's ear cut (ParaView's Triangulate filter and display option; its plain renderer
  // fills a polygon as a fan, wrong for any concave one) fails on coincident points.
  const double beta = -0.5 * pitch;
  const double delta = kSlitHalfWidth * pitch;
  const double chord = r_root * std::cos((0.5 - kRootHalfWidth) * pitch);  // land's distance
  auto on_land = [&](double a) { return polar(chord / std::cos(a - beta), a); };
  pts.reserve(static_cast<std::size_t>(n_rim) + 1 + teeth.size() + 2);
  for (int j = 0; j <= n_rim; ++j)
    pts.push_back(polar(r_rim, beta + delta + (2 * kPi - 2 * delta) * j / n_rim));
  pts.push_back(on_land(beta - delta));
  for (std::size_t i = teeth.size(); i-- > 0;) pts.push_back(teeth[i]);  // clockwise: the hole
  pts.push_back(on_land(beta + delta));  // the closing edge runs back out to the rim
  return pts;
}

vtkNew<vtkDoubleArray> vec3_array(const char* name, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(n);
  return a;
}

}  // namespace

struct VtkSeries::Impl {
  fs::path dir;
  std::string basename;
  std::vector<BodyShape> bodies;
  std::vector<MeshLink> meshes;
  std::vector<RingShape> rings;
  double scale = 1.0;
  std::vector<std::vector<Eigen::Vector2d>> outlines;  // per body, in the body frame
  std::string pvd_path;
  std::string pvd_entries;  // one <DataSet .../> line per complete step
  int steps = 0;
  double last_time = 0;

  std::string pvd_text() const {
    return "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n" +
           pvd_entries +
           "  </Collection>\n"
           "</VTKFile>\n";
  }

  vtkNew<vtkPolyData> build(double time, const std::vector<BodyState>& st,
                            const std::vector<double>& mesh_force) const;
  vtkNew<vtkUnstructuredGrid> build_ring(double time, const RingShape& shape,
                                         const RingState& st) const;
};

VtkSeries::VtkSeries(std::string dir, std::string basename, std::vector<BodyShape> bodies,
                     std::vector<MeshLink> meshes, double displacement_scale,
                     std::vector<RingShape> rings)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (dir.empty()) dir = ".";
  if (basename.empty() || basename.find('/') != std::string::npos || basename == "." ||
      basename == "..")
    throw std::invalid_argument("VTK output: basename must be a plain file name, got '" + basename +
                                "'");
  if (!std::isfinite(displacement_scale) || displacement_scale < 0)
    throw std::invalid_argument("VTK output: displacement_scale must be finite and >= 0");
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyShape& b = bodies[i];
    const std::string what = "VTK output: body " + std::to_string(i) + " '" + b.name + "': ";
    if (!finite(b.centre)) throw std::invalid_argument(what + "centre is not finite");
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
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const MeshLink& l = meshes[i];
    const std::string what = "VTK output: mesh " + std::to_string(i) + " '" + l.name + "': ";
    if (l.body_a < 0 || l.body_a >= nb || l.body_b < 0 || l.body_b >= nb)
      throw std::invalid_argument(what + "body index out of range [0, " + std::to_string(nb) + ")");
    if (l.body_a == l.body_b) throw std::invalid_argument(what + "links a body to itself");
  }

  m.dir = dir;
  m.basename = std::move(basename);
  m.bodies = std::move(bodies);
  m.meshes = std::move(meshes);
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
  m.rings = std::move(rings);
  m.scale = displacement_scale;
  for (const BodyShape& b : m.bodies) m.outlines.push_back(body_outline(b));
  m.pvd_path = (m.dir / (m.basename + ".pvd")).string();

  std::error_code ec;
  fs::create_directories(m.dir, ec);
  if (ec || !fs::is_directory(m.dir))
    throw OutputError("VTK output: cannot create directory " + m.dir.string() +
                      (ec ? ": " + ec.message() : std::string()));
  // An empty, valid collection at once: a stale .pvd of an earlier run in the same folder never
  // lists files that this run is about to overwrite, and an unwritable folder fails here.
  write_text_atomic(m.pvd_path, m.pvd_text());
}

VtkSeries::~VtkSeries() = default;

int VtkSeries::steps_written() const {
  return impl_->steps;
}

const std::string& VtkSeries::pvd_path() const {
  return impl_->pvd_path;
}

vtkNew<vtkPolyData> VtkSeries::Impl::build(double time, const std::vector<BodyState>& st,
                                           const std::vector<double>& mesh_force) const {
  const vtkIdType nb = static_cast<vtkIdType>(bodies.size());
  const vtkIdType nm = static_cast<vtkIdType>(meshes.size());
  vtkIdType n_pts = 2 * nm;
  for (const auto& o : outlines) n_pts += static_cast<vtkIdType>(o.size());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n_pts);
  auto disp = vec3_array("displacement_m", n_pts);
  auto rot = vec3_array("rotation_rad", n_pts);
  auto vel = vec3_array("velocity_m_per_s", n_pts);
  auto force = vec3_array("force_N", n_pts);
  vtkIdType next = 0;
  auto add_point = [&](const Vec3& x, const BodyState& s) {
    points->SetPoint(next, x.data());
    disp->SetTypedTuple(next, s.displacement.data());
    rot->SetTypedTuple(next, s.rotation.data());
    vel->SetTypedTuple(next, s.velocity.data());
    force->SetTypedTuple(next, s.force.data());
    return next++;
  };
  auto placed_centre = [&](std::size_t b) -> Vec3 {
    return bodies[b].centre + st[b].centre_offset + scale * st[b].displacement;
  };

  // vtkPolyData numbers its cells verts, lines, polys, strips: the mesh lines come first.
  vtkNew<vtkCellArray> lines, polys;
  vtkNew<vtkIntArray> body_id, kind, mesh_id;
  body_id->SetName("body_id");
  kind->SetName("kind");
  mesh_id->SetName("mesh_id");
  vtkNew<vtkDoubleArray> mforce;
  mforce->SetName("mesh_force_N");
  for (vtkIdType k = 0; k < nm; ++k) {
    const MeshLink& l = meshes[k];
    const vtkIdType ids[2] = {add_point(placed_centre(l.body_a), st[l.body_a]),
                              add_point(placed_centre(l.body_b), st[l.body_b])};
    lines->InsertNextCell(2, ids);
    body_id->InsertNextValue(-1);
    kind->InsertNextValue(1);
    mesh_id->InsertNextValue(static_cast<int>(k));
    mforce->InsertNextValue(mesh_force[k]);
  }
  std::vector<vtkIdType> ids;
  for (vtkIdType b = 0; b < nb; ++b) {
    const BodyState& s = st[b];
    const Vec3 c = placed_centre(b);
    const double angle = s.nominal_angle + scale * s.rotation.z();
    const double ca = std::cos(angle), sa = std::sin(angle);
    ids.clear();
    for (const Eigen::Vector2d& q : outlines[b]) {
      const Vec3 x = c + Vec3(ca * q.x() - sa * q.y(), sa * q.x() + ca * q.y(), 0);
      ids.push_back(add_point(x, s));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    body_id->InsertNextValue(static_cast<int>(b));
    kind->InsertNextValue(0);
    mesh_id->InsertNextValue(-1);
    mforce->InsertNextValue(0.0);
  }

  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(body_id);
  pd->GetCellData()->AddArray(kind);
  pd->GetCellData()->AddArray(mesh_id);
  pd->GetCellData()->AddArray(mforce);
  pd->GetPointData()->AddArray(disp);
  pd->GetPointData()->AddArray(rot);
  pd->GetPointData()->AddArray(vel);
  pd->GetPointData()->AddArray(force);

  vtkNew<vtkDoubleArray> t;
  t->SetName("TIME");
  t->InsertNextValue(time);
  vtkNew<vtkDoubleArray> sc;
  sc->SetName("displacement_scale");
  sc->InsertNextValue(scale);
  vtkNew<vtkStringArray> bnames, mnames;
  bnames->SetName("body_names");
  mnames->SetName("mesh_names");
  vtkNew<vtkDoubleArray> fw;
  fw->SetName("face_width_m");
  for (const BodyShape& b : bodies) {
    bnames->InsertNextValue(b.name);
    fw->InsertNextValue(b.face_width);
  }
  for (const MeshLink& l : meshes) mnames->InsertNextValue(l.name);
  vtkFieldData* fd = pd->GetFieldData();
  fd->AddArray(t);
  fd->AddArray(sc);
  fd->AddArray(bnames);
  fd->AddArray(mnames);
  fd->AddArray(fw);
  return pd;
}

vtkNew<vtkUnstructuredGrid> VtkSeries::Impl::build_ring(double time, const RingShape& shape,
                                                        const RingState& st) const {
  const vtkIdType n = static_cast<vtkIdType>(shape.points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto disp = vec3_array("displacement_m", n);
  for (vtkIdType j = 0; j < n; ++j) {
    const Vec3 x = shape.points[j] + scale * st.displacement[j];
    points->SetPoint(j, x.data());
    disp->SetTypedTuple(j, st.displacement[j].data());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(shape.cells.size()));
  for (const std::vector<int>& c : shape.cells) {  // gmsh's hexahedron order is VTK's
    vtkIdType ids[8];
    for (std::size_t i = 0; i < c.size(); ++i) ids[i] = c[i];
    grid->InsertNextCell(c.size() == 8 ? VTK_HEXAHEDRON : VTK_QUAD,
                         static_cast<vtkIdType>(c.size()), ids);
  }
  grid->GetPointData()->AddArray(disp);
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
  t->SetName("TIME");
  t->InsertNextValue(time);
  grid->GetFieldData()->AddArray(t);
  return grid;
}

void VtkSeries::write(double time, const std::vector<BodyState>& bodies,
                      const std::vector<double>& mesh_force, const std::vector<RingState>& rings) {
  Impl& m = *impl_;
  if (bodies.size() != m.bodies.size())
    throw std::invalid_argument("VTK output: " + std::to_string(bodies.size()) +
                                " body states for " + std::to_string(m.bodies.size()) + " bodies");
  if (mesh_force.size() != m.meshes.size())
    throw std::invalid_argument("VTK output: " + std::to_string(mesh_force.size()) +
                                " mesh forces for " + std::to_string(m.meshes.size()) + " meshes");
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

  vtkNew<vtkPolyData> pd = m.build(time, bodies, mesh_force);

  char num[32];
  std::snprintf(num, sizeof num, "_%06d", m.steps);
  const std::string stem = m.basename + num;
  const std::string body_file = stem + ".vtp";
  const fs::path path = m.dir / body_file;

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(pd);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  writer->WriteToOutputStringOn();  // the file itself is written below: temp file + rename
  if (writer->Write() != 1)
    throw OutputError("VTK output: vtkXMLPolyDataWriter failed for " + path.string());
  write_text_atomic(path.string(), writer->GetOutputString());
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
      w->SetDataModeToAppended();
      w->EncodeAppendedDataOff();
      w->SetCompressorTypeToZLib();
      w->SetHeaderTypeToUInt64();
      w->WriteToOutputStringOn();
      if (w->Write() != 1)
        throw OutputError("VTK output: vtkXMLUnstructuredGridWriter failed for " +
                          (m.dir / ring_file).string());
      write_text_atomic((m.dir / ring_file).string(), w->GetOutputString());
      vtm += "    <DataSet index=\"" + std::to_string(r + 1) + "\" name=\"" +
             xml_escape(m.rings[r].name) + "\" file=\"" + xml_escape(ring_file) + "\"/>\n";
    }
    vtm += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
    file = stem + ".vtm";
    write_text_atomic((m.dir / file).string(), vtm);
  }

  std::string entries = m.pvd_entries;
  entries += "    <DataSet timestep=\"" + number_text(time) + "\" group=\"\" part=\"0\" file=\"" +
             xml_escape(file) + "\"/>\n";
  std::swap(m.pvd_entries, entries);
  try {
    write_text_atomic(m.pvd_path, m.pvd_text());
  } catch (...) {
    std::swap(m.pvd_entries, entries);  // the step is not listed: keep the state unchanged
    throw;
  }
  m.steps += 1;
  m.last_time = time;
}

}  // namespace hygear::output
