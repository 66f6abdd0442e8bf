// The 3-D scene of VtkSeries: closed body surfaces across the face width, meshes on their lines
// of action, shaft polylines, TimeValue and one unit style in every file, the .pvd after a
// killed writer.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <vtkAbstractArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include "output/vtk_series.hpp"
#include "support/case_text.hpp"
#include "support/vtk_read.hpp"

namespace fs = std::filesystem;
using hygear::Vec3;
using namespace hygear::output;
using hygear::test::cell_faces;
using hygear::test::cell_points;
using hygear::test::point;
using hygear::test::read_vtp;
using hygear::test::TempFolder;

namespace {

/// A pinion and a wheel side by side at z = 0.3 (the wheel without a face width: drawn with the
/// default thickness), a ring gear around the pinion, a shaft node at z = 0.9.
std::vector<BodyShape> scene_bodies() {
  BodyShape pinion{"pinion", Vec3(0, 0, 0.3), 0.055, 0.0475, 22, false, 0.08};
  BodyShape wheel{"wheel", Vec3(0.25, 0, 0.3), 0.205, 0.1925, 80, false, 0.0};
  BodyShape ring{"ring", Vec3(0, 0, 0.3), 0.3, 0.31, 60, true, 0.1};
  BodyShape node{"node", Vec3(0, 0, 0.9), 0.03, 0, 0, false, 0.0};
  return {pinion, wheel, ring, node};
}

std::vector<MeshLink> scene_meshes() {
  return {{"pinion-wheel", 0, 1, 0.05, 0.04}, {"ring-wheel", 2, 1, 0.28, 0.0}};
}

std::vector<BodyState> scene_states() {
  std::vector<BodyState> s(4);
  for (std::size_t b = 0; b < s.size(); ++b) {
    s[b].displacement = Vec3(1e-5 * (b + 1), -2e-5, 3e-6 * b);
    s[b].rotation = Vec3(0, 0, 1e-4 * b);
    s[b].nominal_angle = 0.4 * b;
  }
  return s;
}

std::vector<MeshValues> scene_mesh_values() {
  const double alpha = 0.35, beta = 0.2;  // pressure and base helix angles
  const Vec3 n0(std::sin(alpha) * std::cos(beta), std::cos(alpha) * std::cos(beta),
                -std::sin(beta));
  return {{5e4, n0}, {2e4, Vec3(-std::sin(alpha), std::cos(alpha), 0)}};
}

double value(vtkPolyData* pd, const char* name, vtkIdType cell) {
  vtkDataArray* a = pd->GetCellData()->GetArray(name);
  REQUIRE(a != nullptr);
  return a->GetTuple1(cell);
}

/// The DataSet entries (file names) of a .pvd, parsed as XML.
std::vector<std::string> pvd_files(const fs::path& pvd) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.c_str());
  REQUIRE(parser->Parse() == 1);
  vtkXMLDataElement* coll = parser->GetRootElement()->FindNestedElementWithName("Collection");
  REQUIRE(coll != nullptr);
  std::vector<std::string> files;
  for (int i = 0; i < coll->GetNumberOfNestedElements(); ++i)
    files.push_back(coll->GetNestedElement(i)->GetAttribute("file"));
  return files;
}

/// Every array name: a physical quantity ends in its SI unit, the rest (ids, names, factors)
/// are listed; TimeValue is VTK's own name.
void check_names(vtkFieldData* data) {
  static const std::regex unit(".+_(m|rad|m_per_s|N|Nm|Pa|J_per_m3)");
  static const std::set<std::string> plain = {
      "kind",       "body_id",    "mesh_id",     "shaft_id",           "face",     "name",
      "body_names", "mesh_names", "shaft_names", "displacement_scale", "TimeValue"};
  for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
    const std::string n = data->GetAbstractArray(i)->GetName();
    INFO("array " << n);
    CHECK((std::regex_match(n, unit) || plain.count(n) == 1));
  }
}

void check_time_value(vtkFieldData* fd, double t) {
  vtkDataArray* a = fd->GetArray("TimeValue");
  REQUIRE(a != nullptr);
  CHECK(std::string(a->GetClassName()) == "vtkDoubleArray");
  REQUIRE(a->GetNumberOfTuples() == 1);
  CHECK(a->GetTuple1(0) == t);
}

}  // namespace

TEST_CASE("VtkSeries scene: every body a closed surface at z = axial position +- b/2",
          "[output][vtk]") {
  const TempFolder tmp;
  const auto shapes = scene_bodies();
  const double scale = 100;
  VtkSeries series(tmp.path().string(), "s", shapes, scene_meshes(), scale, {}, {{"line", {0, 3}}});
  const auto st = scene_states();
  series.write(0.0, st, scene_mesh_values());
  auto pd = read_vtp(tmp.path() / "s_000000.vtp");

  vtkDataArray* fw = pd->GetFieldData()->GetArray("face_width_m");
  REQUIRE(fw != nullptr);
  for (std::size_t b = 0; b < shapes.size(); ++b) {
    INFO("body " << shapes[b].name);
    const double width = fw->GetTuple1(static_cast<vtkIdType>(b));
    CHECK(width > 0);  // the wheel and the node: the default thickness
    CHECK(width == (shapes[b].face_width > 0 ? shapes[b].face_width
                                             : kDefaultThickness * shapes[b].outer_radius));
    // Directed edges of the body's polygons (its side strip as triangles): each once, and its
    // reverse once (closed and consistently oriented: every edge shared by exactly two).
    std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
    const double z = shapes[b].centre.z() + scale * st[b].displacement.z();
    int polygons = 0;
    for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) {
      if (value(pd, "kind", c) != 0 || value(pd, "body_id", c) != static_cast<double>(b)) continue;
      ++polygons;
      for (const auto& ids : cell_faces(pd, c))
        for (std::size_t i = 0; i < ids.size(); ++i) {
          ++edges[{ids[i], ids[(i + 1) % ids.size()]}];
          const double dz = point(pd, ids[i]).z() - z;
          CHECK(std::abs(std::abs(dz) - 0.5 * width) < 1e-7);  // Float32 points
        }
    }
    CHECK(polygons == 3);  // bottom, top, side
    bool closed = true;
    for (const auto& [e, count] : edges)
      closed &=
          count == 1 && edges.count({e.second, e.first}) == 1 && edges.at({e.second, e.first}) == 1;
    CHECK(closed);
  }
  // The shaft: a polyline through the placed centres of its bodies.
  const vtkIdType shaft_cell = 2;  // after the two meshes
  CHECK(value(pd, "kind", shaft_cell) == 2);
  CHECK(value(pd, "shaft_id", shaft_cell) == 0);
  const auto ids = cell_points(pd, shaft_cell);
  REQUIRE(ids.size() == 2);
  for (int j = 0; j < 2; ++j) {
    const int b = j == 0 ? 0 : 3;
    CHECK((point(pd, ids[j]) - (shapes[b].centre + scale * st[b].displacement)).norm() < 1e-6);
  }
}

TEST_CASE("VtkSeries scene: a mesh is a segment of its line of action through the pitch point",
          "[output][vtk]") {
  const TempFolder tmp;
  const auto shapes = scene_bodies();
  const auto links = scene_meshes();
  const double scale = 50;
  VtkSeries series(tmp.path().string(), "s", shapes, links, scale);
  const auto st = scene_states();
  const auto mv = scene_mesh_values();
  series.write(0.0, st, mv);
  auto pd = read_vtp(tmp.path() / "s_000000.vtp");
  for (vtkIdType k = 0; k < 2; ++k) {
    INFO("mesh " << links[k].name);
    CHECK(value(pd, "mesh_id", k) == k);
    CHECK(value(pd, "mesh_force_N", k) == mv[k].force);
    const auto ids = cell_points(pd, k);
    REQUIRE(ids.size() == 2);
    const Vec3 p0 = point(pd, ids[0]), p1 = point(pd, ids[1]);
    // Along the mesh normal, from a's side into b ...
    CHECK((p1 - p0).normalized().dot(mv[k].normal) == Approx(1).epsilon(1e-6));  // Float32
    const double length = links[k].length > 0 ? links[k].length : 0.25 * 0.205;
    CHECK((p1 - p0).norm() == Approx(length).epsilon(1e-5));
    // ... centred on the pitch point: a's placed centre + r_a towards b, in a's mid plane.
    const int a = links[k].body_a, b = links[k].body_b;
    const Vec3 ca = shapes[a].centre + scale * st[a].displacement;
    Vec3 e = shapes[b].centre - shapes[a].centre;
    e.z() = 0;
    const Vec3 pitch = ca + links[k].pitch_radius_a * e.normalized();
    CHECK((0.5 * (p0 + p1) - pitch).norm() < 1e-6);
  }
}

TEST_CASE("VtkSeries scene: TimeValue and one unit style in every file", "[output][vtk]") {
  const TempFolder tmp;
  RingShape rim{"ring", {}, {}};
  for (int j = 0; j < 8; ++j)
    for (const double r : {0.32, 0.34})
      rim.points.emplace_back(r * std::cos(0.785 * j), r * std::sin(0.785 * j), 0.3);
  for (int e = 0; e < 8; ++e)
    rim.cells.push_back({2 * e, 2 * ((e + 1) % 8), 2 * ((e + 1) % 8) + 1, 2 * e + 1});
  VtkSeries series(tmp.path().string(), "s", scene_bodies(), scene_meshes(), 1.0, {rim},
                   {{"line", {0, 3}}});
  RingState rs;
  rs.displacement.assign(16, Vec3(1e-6, 0, 0));
  rs.point_vectors.push_back({"rotation_rad", std::vector<Vec3>(16, Vec3::Zero())});
  for (const char* n : {"strain_energy_density_J_per_m3", "max_fibre_stress_Pa", "hoop_force_N",
                        "bending_moment_Nm"})
    rs.cell_values.push_back({n, std::vector<double>(8, 1.0)});
  const std::vector<double> times = {0.0, 0.001, 0.0025};
  for (const double t : times) series.write(t, scene_states(), scene_mesh_values(), {rs});
  const auto files = pvd_files(series.pvd_path());
  REQUIRE(files.size() == times.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    INFO("step " << i);
    vtkNew<vtkXMLMultiBlockDataReader> reader;
    reader->SetFileName((tmp.path() / files[i]).c_str());
    reader->Update();
    auto* mb = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
    REQUIRE(mb != nullptr);
    REQUIRE(mb->GetNumberOfBlocks() == 2);
    for (unsigned k = 0; k < 2; ++k) {
      auto* ds = vtkDataSet::SafeDownCast(mb->GetBlock(k));
      REQUIRE(ds != nullptr);
      check_time_value(ds->GetFieldData(), times[i]);
      for (vtkFieldData* d : {static_cast<vtkFieldData*>(ds->GetPointData()),
                              static_cast<vtkFieldData*>(ds->GetCellData()), ds->GetFieldData()})
        check_names(d);
    }
  }
}

TEST_CASE("VtkSeries: the .pvd of a killed writer lists every step written", "[output][vtk]") {
  const TempFolder tmp;
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {  // the child writes 4 steps and dies without unwinding (no destructors)
    try {
      VtkSeries series(tmp.path().string(), "k", scene_bodies(), scene_meshes());
      for (int i = 0; i < 4; ++i) series.write(0.1 * i, scene_states(), scene_mesh_values());
      ::_exit(0);  // with the series still open
    } catch (...) {
      ::_exit(2);
    }
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const auto files = pvd_files(tmp.path() / "k.pvd");
  REQUIRE(files.size() == 4);
  for (std::size_t i = 0; i < files.size(); ++i) {
    auto pd = read_vtp(tmp.path() / files[i]);
    check_time_value(pd->GetFieldData(), 0.1 * static_cast<double>(i));
  }
}
