// The housing superelement (case key housing): Matrix Market M, K (C) and the interface map
// (model/housing.hpp, doc/housing.md). Every defect is an input error naming the file and line.
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/case_builder.hpp"
#include "io/input_checks.hpp"

namespace hygear::io {

namespace {

std::string resolve(YamlMap& m, const std::string& key, const std::string& case_file,
                    bool required) {
  const std::string text = required ? m.required_text(key) : m.text(key, "");
  return text.empty() ? "" : case_relative_file(m, key, text, case_file);
}

// A square, symmetric "coordinate real general|symmetric" Matrix Market file.
Mat read_square_matrix(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  int n = 0;
  auto fail = [&](const std::string& what) { throw InputError(file, n, key, what); };
  if (!std::getline(in, line)) fail("empty file; expected a Matrix Market header");
  ++n;
  std::istringstream h(line);
  std::string banner, object, format, field, symmetry;
  h >> banner >> object >> format >> field >> symmetry;
  for (std::string* s : {&object, &format, &field, &symmetry})
    for (char& c : *s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (banner != "%%MatrixMarket" || object != "matrix" || format != "coordinate" ||
      field != "real" || (symmetry != "general" && symmetry != "symmetric"))
    fail("expected '%%MatrixMarket matrix coordinate real general' (or symmetric), got '" + line +
         "'");
  const bool lower_only = symmetry == "symmetric";
  bool sized = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line[0] != '%') {
      sized = true;
      break;
    }
  }
  if (!sized) fail("ends before the size line 'rows columns entries'");
  long rows = 0, cols = 0, entries = 0;
  {
    std::istringstream d(line);
    std::string rest;
    if (!(d >> rows >> cols >> entries) || (d >> rest) || rows <= 0 || cols <= 0 || entries < 0)
      fail("expected the size line 'rows columns entries', got '" + line + "'");
  }
  if (entries == 0) fail("announces no entries: the matrix would be zero");
  if (rows != cols)
    fail("a superelement matrix must be square, got " + std::to_string(rows) + " x " +
         std::to_string(cols));
  if (rows > 20000) fail("more than 20000 coordinates: reduce the superelement first");
  Mat A = Mat::Zero(rows, cols);
  for (long k = 0; k < entries; ++k) {
    if (!std::getline(in, line))
      fail("ends after " + std::to_string(k) + " of its " + std::to_string(entries) + " entries");
    ++n;
    std::istringstream e(line);
    long i = 0, j = 0;
    double v = 0;
    std::string rest;
    if (!(e >> i >> j >> v) || (e >> rest))
      fail("expected an entry 'row column value', got '" + line + "'");
    if (i < 1 || i > rows || j < 1 || j > cols)
      fail("entry (" + std::to_string(i) + ", " + std::to_string(j) + ") outside the " +
           std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
    if (!std::isfinite(v)) fail("entry is not a finite number");
    if (lower_only && i < j)
      fail("entry (" + std::to_string(i) + ", " + std::to_string(j) +
           ") above the diagonal: a symmetric Matrix Market file stores the lower triangle only");
    A(i - 1, j - 1) += v;
    if (lower_only && i != j) A(j - 1, i - 1) += v;
  }
  while (std::getline(in, line)) {  // nothing but blank or comment lines may follow
    ++n;
    if (line.find_first_not_of(" \t\r") != std::string::npos && line[0] != '%')
      fail("more entries than the " + std::to_string(entries) + " the size line announces");
  }
  const double scale = A.cwiseAbs().maxCoeff();
  const double asym = (A - A.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-9 * scale)
    throw InputError(file, 0, key,
                     "the matrix is not symmetric (largest |A - A^T| " + std::to_string(asym) +
                         " of largest entry " + std::to_string(scale) + ")");
  return 0.5 * (A + A.transpose());
}

bool parse_direction(const std::string& word, Axis& a) {
  static const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  for (int k = 0; k < 6; ++k)
    if (word == names[k]) return a = static_cast<Axis>(k), true;
  return false;
}

std::vector<HousingInterface> read_interface(const std::string& file, const CaseBuilder& b,
                                             int size) {
  std::ifstream in(file);
  std::string line;
  std::vector<HousingInterface> out;
  std::vector<bool> taken(size, false);
  for (int n = 1; std::getline(in, line); ++n) {
    const auto fail = [&](const std::string& what) {
      throw InputError(file, n, "housing.interface", what);
    };
    const std::size_t hash = line.find('#');
    std::istringstream s(line.substr(0, hash));
    std::string row_text, bearing, direction, rest;
    if (!(s >> row_text)) continue;  // blank or comment
    if (!(s >> bearing >> direction) || (s >> rest))
      fail("expected '<row> <bearing> <direction>', got '" + line + "'");
    char* end = nullptr;
    const long row = std::strtol(row_text.c_str(), &end, 10);
    if (*end != '\0' || row < 1 || row > size)
      fail("row '" + row_text + "' is not a row of the " + std::to_string(size) +
           "-coordinate superelement (1-based)");
    HousingInterface h;
    h.row = static_cast<int>(row - 1);
    if (!parse_direction(direction, h.direction))
      fail("direction '" + direction + "' is not one of x, y, z, rx, ry, rz");
    for (std::size_t i = 0; i < b.model.bearings.size(); ++i)
      if (b.model.bearings[i].name == bearing) h.bearing = static_cast<int>(i);
    if (h.bearing < 0) {
      std::string names;
      for (const Bearing& br : b.model.bearings)
        if (br.other < 0) names += (names.empty() ? "" : ", ") + br.name;
      fail("no bearing is called '" + bearing + "' (bearings to ground: " + names + ")");
    }
    const Bearing& br = b.model.bearings[h.bearing];
    if (br.other >= 0)
      fail("bearing '" + bearing +
           "' joins two bodies; only a bearing to ground sits in the housing");
    if (taken[h.row]) fail("row " + row_text + " is named twice");
    taken[h.row] = true;
    for (const HousingInterface& o : out)
      if (o.bearing == h.bearing && o.direction == h.direction)
        fail("bearing '" + bearing + "' direction " + direction + " is named twice");
    out.push_back(h);
  }
  if (out.empty())
    throw InputError(file, 0, "housing.interface",
                     "names no interface row: no bearing would sit in the housing");
  return out;
}

}  // namespace

void read_housing(YamlMap& root, CaseBuilder& b) {
  auto m = root.map("housing");
  if (!m) return;
  Housing h;
  const std::string& source = b.model.source_file;
  h.stiffness_file = resolve(*m, "stiffness", source, true);
  h.mass_file = resolve(*m, "mass", source, true);
  h.damping_file = resolve(*m, "damping", source, false);
  h.interface_file = resolve(*m, "interface", source, true);
  const double alpha = m->number("rayleigh_alpha", 0, Sign::NonNegative, "1/s");
  const double beta = m->number("rayleigh_beta", 0, Sign::NonNegative, "s");
  if ((alpha > 0 || beta > 0) && !h.damping_file.empty())
    m->fail("rayleigh_beta", "give either a damping matrix or Rayleigh coefficients");
  m->done();
  h.stiffness = read_square_matrix(h.stiffness_file, "housing.stiffness");
  h.mass = read_square_matrix(h.mass_file, "housing.mass");
  const auto same_size = [&](const Mat& A, const std::string& file, const char* key) {
    if (A.rows() != h.stiffness.rows())
      throw InputError(file, 0, key,
                       "has " + std::to_string(A.rows()) + " coordinates, the stiffness " +
                           std::to_string(h.stiffness.rows()));
  };
  same_size(h.mass, h.mass_file, "housing.mass");
  if (Eigen::LLT<Mat>(h.mass).info() != Eigen::Success)
    throw InputError(h.mass_file, 0, "housing.mass", "the mass matrix is not positive definite");
  if (!h.damping_file.empty()) {
    h.damping = read_square_matrix(h.damping_file, "housing.damping");
    same_size(h.damping, h.damping_file, "housing.damping");
  } else {
    h.damping = alpha * h.mass + beta * h.stiffness;
  }
  h.interface = read_interface(h.interface_file, b, h.size());
  Body body;
  body.name = "housing";
  body.role = BodyRole::Housing;
  if (b.find_body(body.name) >= 0)
    m->fail("stiffness", "a body is already called 'housing', the superelement's name");
  h.body = b.add_body(std::move(body), BodySpec{});
  b.model.housing = std::move(h);
}

}  // namespace hygear::io
