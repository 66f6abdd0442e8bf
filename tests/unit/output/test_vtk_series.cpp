// VtkSeries: per-step .vtp files read back with VTK's own reader, and the .pvd collection
// (valid after every step, lists only complete files).
#include <unistd.h>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <catch2/catch.hpp>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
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
using hygear::kPi;
using hygear::Vec3;
using hygear::output::BodyShape;
using hygear::output::BodyState;
using hygear::output::MeshLink;
using hygear::output::MeshValues;
using hygear::output::VtkSeries;
using hygear::test::cell_points;
using hygear::test::point;
using hygear::test::read_vtp;
using hygear::test::TempFolder;

namespace {

std::vector<BodyShape> three_bodies() {
  BodyShape gear;
  gear.name = "sun";
  gear.centre = Vec3(0, 0, 0);
  gear.outer_radius = 0.05;   // tip
  gear.inner_radius = 0.045;  // root
  gear.teeth = 20;
  gear.face_width = 0.04;
  BodyShape ring;
  ring.name = "ring";
  ring.centre = Vec3(0, 0, 0.01);
  ring.outer_radius = 0.15;   // tip (the inner circle of an internal gear)
  ring.inner_radius = 0.158;  // root
  ring.teeth = 60;
  ring.internal = true;
  ring.face_width = 0.05;
  BodyShape disc;
  disc.name = "carrier";
  disc.centre = Vec3(0.4, -0.1, 0.02);
  disc.outer_radius = 0.12;
  disc.face_width = 0.03;
  return {gear, ring, disc};
}

std::vector<MeshLink> two_meshes() {
  return {{"sun-ring", 0, 1, 0.0, 0.0}, {"ring-carrier", 1, 2, 0.1, 0.03}};
}

std::vector<BodyState> states(int step) {
  std::vector<BodyState> s(3);
  for (int b = 0; b < 3; ++b) {
    const double f = 1e-6 * (step + 1) * (b + 1);
    s[b].displacement = Vec3(3 * f, -2 * f, 0.5 * f);
    s[b].rotation = Vec3(0.1 * f, -0.2 * f, 4 * f);
    s[b].nominal_angle = 0.3 * step * (b + 1);
    s[b].velocity = Vec3(1.5 * f, 2.5 * f, -f);
    s[b].force = Vec3(100 * (b + 1) + step, -50.0 * b, 7.0 * step);
  }
  s[1].centre_offset = Vec3(0.002 * step, 0.001, 0);  // e.g. carried round
  return s;
}

std::vector<MeshValues> forces(int step) {
  const double a = 0.2 * step;
  return {{1000.0 + 10 * step, Vec3(std::cos(a), std::sin(a), 0)},
          {-250.5 * (step + 1), Vec3(0.6, 0.0, -0.8)}};
}

vtkDataArray* array(vtkFieldData* data, const char* name, int components) {
  INFO("array " << name);
  vtkDataArray* a = data->GetArray(name);
  REQUIRE(a != nullptr);
  CHECK(a->GetNumberOfComponents() == components);
  return a;
}

Vec3 tuple3(vtkDataArray* a, vtkIdType i) {
  double v[3];
  a->GetTuple(i, v);
  return Vec3(v[0], v[1], v[2]);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct PvdEntry {
  double timestep;
  std::string file;
};

/// Parses the .pvd with VTK's XML parser (so it must be well-formed XML) and returns its
/// DataSet entries.
std::vector<PvdEntry> parse_pvd(const std::string& path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  REQUIRE(parser->Parse() == 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  REQUIRE(root != nullptr);
  CHECK(std::string(root->GetName()) == "VTKFile");
  CHECK(std::string(root->GetAttribute("type")) == "Collection");
  vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
  REQUIRE(coll != nullptr);
  std::vector<PvdEntry> out;
  for (int i = 0; i < coll->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = coll->GetNestedElement(i);
    REQUIRE(std::string(e->GetName()) == "DataSet");
    REQUIRE(e->GetAttribute("timestep") != nullptr);
    REQUIRE(e->GetAttribute("file") != nullptr);
    out.push_back({std::stod(e->GetAttribute("timestep")), e->GetAttribute("file")});
  }
  return out;
}

double cross2(const Vec3& a, const Vec3& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Area of a polygon cell (shoelace, signed: > 0 counter-clockwise about +z) and the area of
/// vtkPolygon's own triangulation (what ParaView renders); equal iff the ear cut covers it.
void polygon_areas(vtkPolyData* pd, vtkIdType cell, double& shoelace, double& triangulated) {
  const std::vector<vtkIdType> ids = cell_points(pd, cell);
  shoelace = 0;
  for (std::size_t i = 0; i < ids.size(); ++i)
    shoelace += 0.5 * cross2(point(pd, ids[i]), point(pd, ids[(i + 1) % ids.size()]));
  vtkNew<vtkPolygon> poly;
  poly->Initialize(static_cast<vtkIdType>(ids.size()), ids.data(), pd->GetPoints());
  vtkNew<vtkIdList> tris;
  REQUIRE(poly->Triangulate(tris) == 1);
  triangulated = 0;
  for (vtkIdType t = 0; t + 2 < tris->GetNumberOfIds(); t += 3) {
    const Vec3 a = point(pd, ids[tris->GetId(t)]);
    const Vec3 b = point(pd, ids[tris->GetId(t + 1)]);
    const Vec3 c = point(pd, ids[tris->GetId(t + 2)]);
    triangulated += 0.5 * std::abs(cross2(b - a, c - a));
  }
}

}  // namespace

TEST_CASE("VtkSeries writes readable PolyData steps and a valid collection", "[output][vtk]") {
  const TempFolder tmp;
  const fs::path dir = tmp.path() / "nested" / "vtk";  // created by the constructor
  const double scale = 50;
  const auto shapes = three_bodies();
  const auto meshes = two_meshes();
  const std::vector<double> times = {0.0, 1e-3, 2.5e-3};
  {
    VtkSeries series(dir.string(), "case", shapes, meshes, scale);
    CHECK(fs::is_directory(dir));
    CHECK(series.pvd_path() == (dir / "case.pvd").string());
    CHECK(series.steps_written() == 0);
    CHECK(parse_pvd(series.pvd_path()).empty());  // valid (empty) before the first step

    for (int step = 0; step < 3; ++step) {
      series.write(times[step], states(step), forces(step));
      CHECK(series.steps_written() == step + 1);
      // Valid after every single step, listing exactly the steps so far, all present.
      const auto entries = parse_pvd(series.pvd_path());
      REQUIRE(entries.size() == static_cast<std::size_t>(step + 1));
      for (int i = 0; i <= step; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "case_%06d.vtp", i);
        CHECK(entries[i].file == name);  // relative to the .pvd
        CHECK(entries[i].timestep == times[i]);
        CHECK(fs::is_regular_file(dir / entries[i].file));
      }
    }
  }
  for (const auto& e : fs::directory_iterator(dir))  // no temp files left behind
    CHECK(e.path().extension() != ".part");
  const std::string pvd = read_text(dir / "case.pvd");
  CHECK(pvd.find("type=\"Collection\"") != std::string::npos);
  CHECK(pvd.find("timestep=\"0.0025\"") != std::string::npos);

  for (int step = 0; step < 3; ++step) {
    INFO("step " << step);
    const auto st = states(step);
    const auto mv = forces(step);
    char name[32];
    std::snprintf(name, sizeof name, "case_%06d.vtp", step);
    // Uncompressed raw binary appended data, serialised once and rewritten in place, without
    // the first step's value ranges (doc/performance.md, "VTK output").
    const std::string raw = read_text(dir / name);
    CHECK(raw.find("compressor=") == std::string::npos);
    CHECK(raw.find("RangeMin") == std::string::npos);
    CHECK(raw.find("<AppendedData encoding=\"raw\">") != std::string::npos);

    auto pd = read_vtp(dir / name);
    // 2 meshes, then per body 2 faces (polygons), then per body its side (a triangle strip).
    REQUIRE(pd->GetNumberOfCells() == 2 + 3 * 3);
    CHECK(pd->GetNumberOfPolys() == 2 * 3);
    CHECK(pd->GetNumberOfStrips() == 3);
    CHECK(pd->GetNumberOfLines() == 2);

    vtkCellData* cd = pd->GetCellData();
    vtkDataArray* body_id = array(cd, "body_id", 1);
    vtkDataArray* kind = array(cd, "kind", 1);
    vtkDataArray* mesh_id = array(cd, "mesh_id", 1);
    vtkDataArray* face = array(cd, "face", 1);
    vtkDataArray* mforce = array(cd, "mesh_force_N", 1);
    CHECK(std::string(body_id->GetClassName()) == "vtkIntArray");
    auto* cell_name = vtkStringArray::SafeDownCast(cd->GetAbstractArray("name"));
    REQUIRE(cell_name != nullptr);
    REQUIRE(cell_name->GetNumberOfValues() == pd->GetNumberOfCells());
    vtkDataArray* rot = array(cd, "rotation_rad", 3);  // a body's, on its cells
    vtkDataArray* vel = array(cd, "velocity_m_per_s", 3);
    vtkDataArray* frc = array(cd, "force_N", 3);
    vtkPointData* ptd = pd->GetPointData();
    vtkDataArray* disp = array(ptd, "displacement_m", 3);
    REQUIRE(disp->GetNumberOfTuples() == pd->GetNumberOfPoints());

    vtkFieldData* fd = pd->GetFieldData();
    vtkDataArray* time = array(fd, "TimeValue", 1);
    REQUIRE(time->GetNumberOfTuples() == 1);
    CHECK(time->GetTuple1(0) == times[step]);
    auto* bnames = vtkStringArray::SafeDownCast(fd->GetAbstractArray("body_names"));
    auto* mnames = vtkStringArray::SafeDownCast(fd->GetAbstractArray("mesh_names"));
    REQUIRE(bnames != nullptr);
    REQUIRE(mnames != nullptr);
    REQUIRE(bnames->GetNumberOfValues() == 3);
    REQUIRE(mnames->GetNumberOfValues() == 2);
    for (int b = 0; b < 3; ++b) CHECK(bnames->GetValue(b) == shapes[b].name);
    for (int k = 0; k < 2; ++k) CHECK(mnames->GetValue(k) == meshes[k].name);
    vtkDataArray* fw = array(fd, "face_width_m", 1);
    REQUIRE(fw->GetNumberOfTuples() == 3);
    for (int b = 0; b < 3; ++b) CHECK(fw->GetTuple1(b) == shapes[b].face_width);
    CHECK(array(fd, "displacement_scale", 1)->GetTuple1(0) == scale);

    auto placed = [&](int b) {
      return Vec3(shapes[b].centre + st[b].centre_offset + scale * st[b].displacement);
    };
    // Float32 vectors: the values to 7 significant digits.
    auto same = [](const Vec3& written, const Vec3& v) {
      return (written - v).norm() <= 1e-7 * v.norm();
    };
    auto check_point_fields = [&](vtkIdType p, int b) {
      CHECK(same(tuple3(disp, p), st[b].displacement));
    };
    auto check_cell_fields = [&](vtkIdType c, int b) {
      CHECK(same(tuple3(rot, c), st[b].rotation));
      CHECK(same(tuple3(vel, c), st[b].velocity));
      CHECK(same(tuple3(frc, c), st[b].force));
    };

    int faces_seen = 0, meshes_seen = 0;
    for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) {
      INFO("cell " << c);
      const std::vector<vtkIdType> ids = cell_points(pd, c);
      if (kind->GetTuple1(c) == 1) {  // mesh line
        ++meshes_seen;
        CHECK(pd->GetCellType(c) == VTK_LINE);
        CHECK(body_id->GetTuple1(c) == -1);
        const int k = static_cast<int>(mesh_id->GetTuple1(c));
        REQUIRE((k == 0 || k == 1));
        CHECK(c == k);  // documented order: vtkPolyData puts lines before polygons
        CHECK(cell_name->GetValue(c) == meshes[k].name);
        CHECK(mforce->GetTuple1(c) == mv[k].force);
        REQUIRE(ids.size() == 2);
        check_point_fields(ids[0], meshes[k].body_a);
        check_point_fields(ids[1], meshes[k].body_b);
        CHECK(tuple3(frc, c).norm() == 0);  // body fields are 0 on meshes
        continue;
      }
      CHECK(kind->GetTuple1(c) == 0);
      CHECK((pd->GetCellType(c) == VTK_POLYGON || pd->GetCellType(c) == VTK_TRIANGLE_STRIP));
      CHECK(mesh_id->GetTuple1(c) == -1);
      CHECK(mforce->GetTuple1(c) == 0);
      const int b = static_cast<int>(body_id->GetTuple1(c));
      REQUIRE((b >= 0 && b < 3));
      CHECK(cell_name->GetValue(c) == shapes[b].name);
      for (vtkIdType p : ids) check_point_fields(p, b);
      check_cell_fields(c, b);
      const int side = static_cast<int>(face->GetTuple1(c));
      if (side == 0) {  // the side: a strip round the outline and back to its start
        CHECK(pd->GetCellType(c) == VTK_TRIANGLE_STRIP);
        CHECK(ids.size() == 2 * static_cast<std::size_t>(b == 0 ? 80 : b == 1 ? 303 : 48) + 2);
        CHECK(ids[0] == ids[ids.size() - 2]);
        continue;
      }
      ++faces_seen;
      const Vec3 centre = placed(b);
      const double angle = st[b].nominal_angle + scale * st[b].rotation.z();
      auto radius = [&](vtkIdType p) {
        const Vec3 d = point(pd, p) - centre;
        CHECK(d.z() == Approx(0.5 * side * shapes[b].face_width).margin(1e-7));  // z +- b/2
        return std::hypot(d.x(), d.y());
      };
      auto polar_angle = [&](vtkIdType p) {
        const Vec3 d = point(pd, p) - centre;
        return std::remainder(std::atan2(d.y(), d.x()) - angle, 2 * kPi);  // in the body frame
      };
      double shoelace = 0, triangulated = 0;
      polygon_areas(pd, c, shoelace, triangulated);
      CHECK(shoelace * side > 0);  // the top face counter-clockwise from +z, the bottom not
      CHECK(triangulated == Approx(std::abs(shoelace)).epsilon(1e-9));  // ParaView fills it
      if (side < 0) {
        for (vtkIdType p : ids) radius(p);
        continue;
      }
      if (b == 2) {  // disc: every point at the radius from the displaced centre
        CHECK(ids.size() == 48);
        for (vtkIdType p : ids) CHECK(radius(p) == Approx(0.12).epsilon(1e-6));
        CHECK(polar_angle(ids[0]) == Approx(0).margin(1e-6));  // turned with the body
        CHECK(shoelace == Approx(0.5 * 48 * 0.12 * 0.12 * std::sin(2 * kPi / 48)));
      } else if (b == 0) {  // 20 teeth: root, tip, tip, root per tooth
        REQUIRE(ids.size() == 80);
        for (std::size_t i = 0; i < ids.size(); ++i) {
          const bool tip = (i % 4 == 1 || i % 4 == 2);
          CHECK(radius(ids[i]) == Approx(tip ? 0.05 : 0.045).epsilon(1e-6));
        }
        // Tooth 0 is centred on the body's x axis, turned by nominal + scaled elastic angle.
        const double pitch = 2 * kPi / 20;
        CHECK(polar_angle(ids[1]) == Approx(-0.15 * pitch).margin(1e-6));
        CHECK(polar_angle(ids[2]) == Approx(0.15 * pitch).margin(1e-6));
        CHECK(shoelace < kPi * 0.05 * 0.05);
        CHECK(shoelace > kPi * 0.045 * 0.045);
      } else {  // internal ring: tooth tips inwards, roots outside, plus an outer rim
        int tips = 0, roots = 0, rim = 0, bridge = 0;
        double r_rim = 0;
        for (vtkIdType p : ids) {
          const double r = radius(p);
          if (std::abs(r - 0.15) < 1e-6) {
            ++tips;
          } else if (std::abs(r - 0.158) < 1e-6) {
            ++roots;
          } else if (r > 0.158) {
            r_rim = r;
            ++rim;
          } else {
            CHECK(r > 0.15);  // the slit's ends on the root land between two teeth
            ++bridge;
          }
        }
        CHECK(tips == 120);
        CHECK(roots == 120);
        CHECK(rim == 61);  // 60 rim segments, open by the hair-wide slit of the keyhole
        CHECK(bridge == 2);
        // The ring's material: inside the rim, outside the root circle, teeth in between.
        const double rim_area = 0.5 * 60 * r_rim * r_rim * std::sin(2 * kPi / 60);
        CHECK(shoelace < rim_area - kPi * 0.15 * 0.15);
        CHECK(shoelace > rim_area - kPi * 0.158 * 0.158);
      }
    }
    CHECK(faces_seen == 6);
    CHECK(meshes_seen == 2);
  }
}

TEST_CASE("VtkSeries outlines triangulate for many tooth counts", "[output][vtk]") {
  // ParaView fills polygons correctly only after vtkPolygon's ear cut (its Triangulate
  // filter / display option): it must succeed and cover exactly the outline, keyholes too.
  std::vector<BodyShape> shapes;
  for (int z : {3, 6, 13, 20, 57, 120, 12, 33, 60, 76, 97, 150, 251}) {
    for (double height : {0.02, 0.12}) {
      BodyShape s;
      s.name = "z" + std::to_string(z);
      s.internal = shapes.size() >= 12;  // the last 7 tooth counts, both heights
      const double r = 0.004 * z;
      s.outer_radius = s.internal ? r * (1 - height / 2) : r * (1 + height / 2);
      s.inner_radius = s.internal ? r * (1 + height / 2) : r * (1 - height / 2);
      s.teeth = z;
      shapes.push_back(s);
    }
  }
  const TempFolder tmp;
  const fs::path& dir = tmp.path();
  VtkSeries series(dir.string(), "t", shapes, {}, 1.0);
  std::vector<BodyState> st(shapes.size());
  for (std::size_t b = 0; b < st.size(); ++b) st[b].nominal_angle = 0.37 * static_cast<double>(b);
  series.write(0, st, {});
  auto pd = read_vtp(dir / "t_000000.vtp");
  vtkDataArray* face = pd->GetCellData()->GetArray("face");
  vtkDataArray* body_id = pd->GetCellData()->GetArray("body_id");
  REQUIRE(face != nullptr);
  std::size_t tops = 0;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) {
    if (face->GetTuple1(c) == 0) continue;
    const BodyShape& s = shapes[static_cast<std::size_t>(body_id->GetTuple1(c))];
    INFO("cell " << c << " teeth " << s.teeth << " internal " << s.internal);
    CHECK(cell_points(pd, c).size() >=
          4 * static_cast<std::size_t>(s.teeth) + (s.internal ? 51 : 0));
    double shoelace = 0, triangulated = 0;
    polygon_areas(pd, c, shoelace, triangulated);
    CHECK(shoelace * face->GetTuple1(c) > 0);
    CHECK(triangulated == Approx(std::abs(shoelace)).epsilon(1e-9));
    tops += face->GetTuple1(c) > 0;
  }
  CHECK(tops == shapes.size());
}

TEST_CASE("VtkSeries: scale 0 draws the nominal geometry, fields stay true", "[output][vtk]") {
  const TempFolder tmp;
  const fs::path& dir = tmp.path();
  auto shapes = three_bodies();
  shapes[1].outer_radius = 0.158;  // an internal gear may give its radii in either order
  shapes[1].inner_radius = 0.15;
  VtkSeries series(dir.string(), "s", shapes, two_meshes(), 0.0);
  auto st = states(1);
  series.write(0.5, st, forces(1));
  auto pd = read_vtp(dir / "s_000000.vtp");
  vtkDataArray* disp = pd->GetPointData()->GetArray("displacement_m");
  vtkDataArray* kind = pd->GetCellData()->GetArray("kind");
  vtkDataArray* body_id = pd->GetCellData()->GetArray("body_id");
  REQUIRE(disp != nullptr);
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) {
    if (kind->GetTuple1(c) != 0) continue;
    const int b = static_cast<int>(body_id->GetTuple1(c));
    const Vec3 centre = shapes[b].centre + st[b].centre_offset;  // offset is not scaled
    for (vtkIdType p : cell_points(pd, c)) {
      CHECK((tuple3(disp, p) - st[b].displacement).norm() <= 1e-7 * st[b].displacement.norm());
      const Vec3 d = point(pd, p) - centre;
      if (b == 2) CHECK(std::hypot(d.x(), d.y()) == Approx(0.12).epsilon(1e-6));
      if (b == 1) CHECK(std::hypot(d.x(), d.y()) >= 0.15 - 1e-6);  // tips still inwards
    }
  }
}

TEST_CASE("VtkSeries: an interrupted series leaves a valid collection", "[output][vtk]") {
  const TempFolder tmp;
  const fs::path& dir = tmp.path();
  // A stale collection from an earlier run in the same folder is replaced at once.
  fs::create_directories(dir);
  std::ofstream(dir / "run.pvd") << "stale";
  std::string pvd;
  {
    VtkSeries series(dir.string(), "run", three_bodies(), two_meshes());
    pvd = series.pvd_path();
    CHECK(parse_pvd(pvd).empty());
    series.write(0.1, states(0), forces(0));
    series.write(0.2, states(1), forces(1));
    // Stop here, as an interrupted run would: no "close" is needed.
  }
  const auto entries = parse_pvd(pvd);
  REQUIRE(entries.size() == 2);
  CHECK(entries[1].timestep == 0.2);
  for (const auto& e : entries)
    CHECK(read_vtp(dir / e.file)->GetNumberOfCells() == 2 + 3 * 3);  // meshes, 3 per body
}

TEST_CASE("VtkSeries rejects invalid inputs", "[output][vtk]") {
  const TempFolder tmp;
  const fs::path& dir = tmp.path();
  const auto shapes = three_bodies();
  using MeshList = std::vector<MeshLink>;

  SECTION("mesh body indices out of range or equal") {
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", shapes, MeshList{{"m", 0, 3}}),
                    std::invalid_argument);
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", shapes, MeshList{{"m", -1, 1}}),
                    std::invalid_argument);
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", shapes, MeshList{{"m", 1, 1}}),
                    std::invalid_argument);
    CHECK_THROWS_WITH(VtkSeries(dir.string(), "x", shapes, MeshList{{"bad-mesh", 0, 7}}),
                      Catch::Contains("bad-mesh"));
  }
  SECTION("bad shapes, basename or scale") {
    auto s = shapes;
    s[0].outer_radius = 0;
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", s, two_meshes()), std::invalid_argument);
    s = shapes;
    s[0].teeth = -3;
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", s, two_meshes()), std::invalid_argument);
    s = shapes;
    s[0].inner_radius = s[0].outer_radius;
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", s, two_meshes()), std::invalid_argument);
    s = shapes;
    s[2].centre.x() = std::nan("");
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", s, two_meshes()), std::invalid_argument);
    CHECK_THROWS_AS(VtkSeries(dir.string(), "", shapes, two_meshes()), std::invalid_argument);
    CHECK_THROWS_AS(VtkSeries(dir.string(), "a/b", shapes, two_meshes()), std::invalid_argument);
    CHECK_THROWS_AS(VtkSeries(dir.string(), "x", shapes, two_meshes(), -1.0),
                    std::invalid_argument);
  }
  SECTION("write: sizes must match, time must increase") {
    VtkSeries series(dir.string(), "x", shapes, two_meshes());
    auto st = states(0);
    st.pop_back();
    CHECK_THROWS_AS(series.write(0, st, forces(0)), std::invalid_argument);
    CHECK_THROWS_AS(series.write(0, states(0), std::vector<MeshValues>(1)), std::invalid_argument);
    CHECK_THROWS_AS(series.write(0, states(0), std::vector<MeshValues>(3)), std::invalid_argument);
    CHECK_THROWS_AS(series.write(std::nan(""), states(0), forces(0)), std::invalid_argument);
    CHECK(series.steps_written() == 0);
    series.write(1.0, states(0), forces(0));
    CHECK_THROWS_AS(series.write(1.0, states(1), forces(1)), std::invalid_argument);
    CHECK_THROWS_AS(series.write(0.5, states(1), forces(1)), std::invalid_argument);
    CHECK(series.steps_written() == 1);
    CHECK(parse_pvd(series.pvd_path()).size() == 1);
    CHECK_FALSE(fs::exists(dir / "x_000001.vtp"));
  }
}

TEST_CASE("VtkSeries reports I/O failures naming the path", "[output][vtk]") {
  const TempFolder tmp;
  const fs::path& base = tmp.path();
  fs::create_directories(base);
  const fs::path blocker = base / "a-file";
  std::ofstream(blocker) << "not a directory";

  SECTION("the directory cannot be created") {
    const fs::path dir = blocker / "vtk";
    try {
      VtkSeries series(dir.string(), "x", three_bodies(), two_meshes());
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK_THAT(e.what(), Catch::Contains(dir.string()));
    }
  }
  SECTION("the directory disappears during the run") {
    const fs::path dir = base / "vtk";
    VtkSeries series(dir.string(), "x", three_bodies(), two_meshes());
    series.write(0, states(0), forces(0));
    fs::remove_all(dir);
    std::ofstream(dir) << "now a file";  // as root, permissions would not stop us: block it
    try {
      series.write(1, states(1), forces(1));
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK_THAT(e.what(), Catch::Contains((dir / "x_000001.vtp").string()));
    }
    CHECK(series.steps_written() == 1);
  }
}

TEST_CASE("VtkSeries with an FE ring: a .vtm of the bodies and the rim, one convention",
          "[output][vtk]") {
  const TempFolder tmp;
  const fs::path& dir = tmp.path();
  // A rim of n quadrangles between radii 0.48 and 0.52 (points 2 j inner, 2 j + 1 outer).
  hygear::output::RingShape rim;
  rim.name = "ring";
  const int n = 12;
  for (int j = 0; j < n; ++j)
    for (const double r : {0.48, 0.52})
      rim.points.emplace_back(r * std::cos(2 * kPi * j / n), r * std::sin(2 * kPi * j / n), 0);
  for (int e = 0; e < n; ++e)
    rim.cells.push_back({2 * e, 2 * ((e + 1) % n), 2 * ((e + 1) % n) + 1, 2 * e + 1});
  const double scale = 20;
  VtkSeries series(dir.string(), "r", three_bodies(), two_meshes(), scale, {rim});
  hygear::output::RingState st;
  hygear::output::PointVectors rotation{"rotation_rad", {}};
  for (int p = 0; p < 2 * n; ++p) {
    st.displacement.emplace_back(1e-5 * p, -2e-6 * p, 0);
    rotation.values.emplace_back(0, 0, 3e-5 * (p % 3));
  }
  st.point_vectors.push_back(rotation);
  for (const char* name : {"strain_energy_density_J_per_m3", "max_fibre_stress_Pa"}) {
    st.cell_values.push_back({name, {}});
    for (int e = 0; e < n; ++e) st.cell_values.back().values.push_back(1e6 * e);
  }
  series.write(0.25, states(1), forces(1), {st});
  REQUIRE(fs::exists(dir / "r_000000.vtm"));
  REQUIRE(fs::exists(dir / "r_000000_ring1.vtu"));
  CHECK(read_text(dir / "r.pvd").find("file=\"r_000000.vtm\"") != std::string::npos);
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName((dir / "r_000000.vtm").string().c_str());
  reader->Update();
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  REQUIRE(mb != nullptr);
  REQUIRE(mb->GetNumberOfBlocks() == 2);
  REQUIRE(vtkPolyData::SafeDownCast(mb->GetBlock(0)) != nullptr);
  auto* grid = vtkUnstructuredGrid::SafeDownCast(mb->GetBlock(1));
  REQUIRE(grid != nullptr);
  CHECK(grid->GetNumberOfPoints() == 2 * n);
  CHECK(grid->GetNumberOfCells() == n);
  vtkDataArray* disp = grid->GetPointData()->GetArray("displacement_m");
  vtkDataArray* rot = grid->GetPointData()->GetArray("rotation_rad");
  REQUIRE(disp != nullptr);
  REQUIRE(rot != nullptr);
  for (int p = 0; p < 2 * n; ++p) {
    CHECK((tuple3(disp, p) - st.displacement[p]).norm() <= 1e-18);
    CHECK((tuple3(rot, p) - rotation.values[p]).norm() <= 1e-18);
    double x[3];
    grid->GetPoint(p, x);  // nominal + scale x displacement, as the bodies
    CHECK((Vec3(x[0], x[1], x[2]) - (rim.points[p] + scale * st.displacement[p])).norm() <= 1e-12);
  }
  for (const char* name : {"strain_energy_density_J_per_m3", "max_fibre_stress_Pa"}) {
    INFO(name);
    vtkDataArray* a = grid->GetCellData()->GetArray(name);
    REQUIRE(a != nullptr);
    CHECK(a->GetNumberOfTuples() == n);
  }
  CHECK(grid->GetCellData()->GetArray("max_fibre_stress_Pa")->GetTuple1(5) == 5e6);
  // A shape whose quadrangles name missing points is refused.
  hygear::output::RingShape bad = rim;
  bad.cells[3][2] = 2 * n;
  CHECK_THROWS_AS(
      VtkSeries((dir / "bad").string(), "r", three_bodies(), two_meshes(), scale, {bad}),
      std::invalid_argument);
  // A state that does not fit the rim is refused, and nothing is listed for it.
  st.cell_values[1].values.pop_back();
  CHECK_THROWS_AS(series.write(0.5, states(1), forces(1), {st}), std::invalid_argument);
  CHECK(series.steps_written() == 1);
}
