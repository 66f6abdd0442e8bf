// FE shafts (a shafts entry with stations): the line's stations, sections and element counts,
// bearings placed on it by axial position, and the expansion into node bodies and beam
// elements (model/shaft.hpp, doc/case-format.md "FE shafts").
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/case_builder.hpp"

namespace hygear::io {

namespace {

/// Positions closer than this are one node [m].
constexpr double kSamePosition = 1e-9;

ShaftLineSpec* find_line(CaseBuilder& b, const std::string& name) {
  for (ShaftLineSpec& s : b.lines)
    if (s.name == name) return &s;
  return nullptr;
}

ShaftSectionSpec read_section(YamlMap& m, double to) {
  ShaftSectionSpec s;
  s.to = to;
  s.outer_diameter = m.required_number("outer_diameter", Sign::Positive, "m");
  s.inner_diameter = m.number("inner_diameter", 0, Sign::NonNegative, "m");
  if (s.inner_diameter >= s.outer_diameter)
    m.fail("inner_diameter", "must be smaller than outer_diameter");
  return s;
}

void read_stations(YamlMap& m, CaseBuilder& b, ShaftLineSpec& line) {
  for (YamlMap& st : m.maps("stations")) {
    ShaftStation s;
    s.at = st.required_number("at", Sign::Any, "m");
    if (!line.stations.empty() && s.at <= line.stations.back().at + kSamePosition)
      st.fail("at", "stations must be in increasing axial position (the previous is at " +
                        std::to_string(line.stations.back().at) + " m)");
    if (st.has("body")) {
      s.body = b.body(st, "body", st.required_text("body"));
      const Body& body = b.model.bodies[s.body];
      if (body.role == BodyRole::Planet) st.fail("body", "a planet cannot sit on a shaft");
      for (const ShaftLineSpec& other : b.lines)
        for (const ShaftStation& o : other.stations)
          if (o.body == s.body)
            st.fail("body",
                    "'" + body.name + "' is already a station of shaft '" + other.name + "'");
      for (const ShaftStation& o : line.stations)
        if (o.body == s.body) st.fail("body", "'" + body.name + "' is on this shaft twice");
      for (const char* k : {"mass", "inertia", "transverse_inertia"})
        if (st.has(k)) st.fail(k, "a body station takes its mass from the body; give it there");
    } else {  // a named shaft node: a body at once, so that later entries can name it
      Body node;
      node.name = st.required_text("name");
      node.role = BodyRole::ShaftNode;
      node.mass = st.number("mass", 0, Sign::NonNegative, "kg");
      node.polar_inertia = st.number("inertia", 0, Sign::NonNegative, "kg m^2");
      node.transverse_inertia = st.number("transverse_inertia", 0, Sign::NonNegative, "kg m^2");
      node.axial_position = s.at;
      if (b.find_body(node.name) >= 0)
        st.fail("name", "'" + node.name + "' is already the name of a body");
      BodySpec spec;
      spec.where = st;
      s.body = b.add_body(std::move(node), std::move(spec));
    }
    st.done();
    line.stations.push_back(s);
  }
  if (line.stations.size() < 2) m.fail("stations", "an FE shaft needs at least two stations");
}

}  // namespace

void read_shaft_line(YamlMap& m, CaseBuilder& b, const std::string& name) {
  ShaftLineSpec line;
  line.name = name;
  read_stations(m, b, line);
  const double first = line.stations.front().at, last = line.stations.back().at;
  line.youngs_modulus = m.number("youngs_modulus", 2.06e11, Sign::Positive, "Pa");
  line.shear_modulus = m.number("shear_modulus", 7.9e10, Sign::Positive, "Pa");
  line.density = m.number("density", b.density, Sign::Positive, "kg/m^3");
  if (m.has("sections")) {
    if (m.has("outer_diameter")) m.fail("outer_diameter", "give either sections or one section");
    for (YamlMap& s : m.maps("sections")) {
      const double to = s.required_number("to", Sign::Any, "m");
      const double from = line.sections.empty() ? first : line.sections.back().to;
      if (to <= from + kSamePosition)
        s.fail("to", "sections must end in increasing axial position, after " +
                         std::to_string(from) + " m");
      line.sections.push_back(read_section(s, to));
      s.done();
    }
    if (line.sections.empty() || std::abs(line.sections.back().to - last) > kSamePosition)
      m.fail("sections",
             "the last section must end at the last station (" + std::to_string(last) + " m)");
  } else {
    line.sections.push_back(read_section(m, last));
  }
  line.elements = m.integer("elements", 0, 1, 100000);
  line.max_element_length = m.number("max_element_length", 0, Sign::Positive, "m");
  if (line.elements > 0 && line.max_element_length > 0)
    m.fail("max_element_length", "give either elements or max_element_length");
  for (const char* k : {"beam", "bodies", "radial", "axial", "tilt", "torsion"})
    if (m.has(k)) m.fail(k, "an FE shaft (with stations) takes no '" + std::string(k) + "'");
  if (auto d = m.map("damping")) {
    line.damping = read_axis_values(*d, "N s/m", "N m s/rad");
    d->done();
  }
  line.where = m;
  b.lines.push_back(std::move(line));
}

void read_bearing_position(YamlMap& m, CaseBuilder& b, int bearing) {
  const std::string shaft = m.required_text("shaft");
  ShaftLineSpec* line = find_line(b, shaft);
  if (!line) {
    std::string names;
    for (const ShaftLineSpec& s : b.lines) names += (names.empty() ? "" : ", ") + s.name;
    m.fail("shaft", "no FE shaft (a shaft with stations) is called '" + shaft + "'" +
                        (names.empty() ? "; the case has none" : "; FE shafts: " + names));
  }
  if (m.has("body")) m.fail("body", "a bearing sits on a body or at a shaft position, not both");
  const double at = m.required_number("at", Sign::Any, "m");
  const double first = line->stations.front().at, last = line->stations.back().at;
  if (at < first - kSamePosition || at > last + kSamePosition)
    m.fail("at", "outside shaft '" + shaft + "' (" + std::to_string(first) + " to " +
                     std::to_string(last) + " m)");
  line->bearings.push_back({at, bearing});
}

void build_shaft_lines(CaseBuilder& b) {
  for (ShaftLineSpec& spec : b.lines) {
    ShaftLine line;
    line.name = spec.name;
    // Key positions: stations, section steps and bearings; each segment between two is cut
    // into `elements` (or ceil(length / max_element_length), default: the outer diameter).
    std::vector<double> keys;
    for (const ShaftStation& s : spec.stations) keys.push_back(s.at);
    for (const ShaftSectionSpec& s : spec.sections) keys.push_back(s.to);
    for (const auto& [at, bearing] : spec.bearings) keys.push_back(at);
    std::sort(keys.begin(), keys.end());
    std::vector<double> unique;
    for (double z : keys)
      if (unique.empty() || z > unique.back() + kSamePosition) unique.push_back(z);
    const auto section_at = [&](double z) -> const ShaftSectionSpec& {
      for (const ShaftSectionSpec& s : spec.sections)
        if (z < s.to - kSamePosition) return s;
      return spec.sections.back();
    };
    std::vector<double> z{unique.front()};
    for (std::size_t k = 0; k + 1 < unique.size(); ++k) {
      const double len = unique[k + 1] - unique[k];
      const ShaftSectionSpec& sec = section_at(0.5 * (unique[k] + unique[k + 1]));
      const double hmax =
          spec.max_element_length > 0 ? spec.max_element_length : sec.outer_diameter;
      const int n = spec.elements > 0 ? spec.elements
                                      : std::max(1, static_cast<int>(std::ceil(len / hmax - 1e-9)));
      for (int i = 1; i <= n; ++i) z.push_back(i == n ? unique[k + 1] : unique[k] + len * i / n);
    }
    // Node bodies: a station's body; any other position gets a plain shaft-node body.
    const int line_index = static_cast<int>(b.model.shaft_lines.size());
    int plain = 0;
    for (double zi : z) {
      int body = -1;
      for (const ShaftStation& s : spec.stations) {
        if (std::abs(s.at - zi) > kSamePosition) continue;
        Body& gear = b.model.bodies[s.body];
        if (gear.axial_position != 0 && std::abs(gear.axial_position - zi) > kSamePosition)
          spec.where->fail("stations", "body '" + gear.name + "' has axial_position " +
                                           std::to_string(gear.axial_position) +
                                           " m but its station is at " + std::to_string(zi) + " m");
        gear.axial_position = zi;
        for (PlanetaryStage& st : b.model.stages)  // planets share their carrier's plane
          if (st.carrier == s.body)
            for (int p : st.planets) b.model.bodies[p].axial_position = zi;
        body = s.body;
      }
      if (body < 0) {
        char name[32];
        std::snprintf(name, sizeof name, ".n%03d", ++plain);
        Body node;
        node.name = spec.name + name;
        node.role = BodyRole::ShaftNode;
        node.axial_position = zi;
        if (b.find_body(node.name) >= 0)
          spec.where->fail("name", "its node '" + node.name + "' is already the name of a body");
        body = b.add_body(std::move(node), BodySpec{});
      }
      line.nodes.push_back(body);
      line.positions.push_back(zi);
    }
    for (const auto& [at, bearing] : spec.bearings)
      for (std::size_t i = 0; i < z.size(); ++i)
        if (std::abs(z[i] - at) <= kSamePosition) b.model.bearings[bearing].body = line.nodes[i];
    // Beam elements; the line's dampers (on the relative motion of its ends, as a one-element
    // shaft's) are shared in series: element e gets c L / L_e.
    const double total = z.back() - z.front();
    for (std::size_t i = 0; i + 1 < z.size(); ++i) {
      const ShaftSectionSpec& sec = section_at(0.5 * (z[i] + z[i + 1]));
      Shaft s;
      char name[32];
      std::snprintf(name, sizeof name, ".e%03d", static_cast<int>(i + 1));
      s.name = spec.name + name;
      s.body_a = line.nodes[i];
      s.body_b = line.nodes[i + 1];
      BeamSection beam;
      beam.length = z[i + 1] - z[i];
      beam.outer_diameter = sec.outer_diameter;
      beam.inner_diameter = sec.inner_diameter;
      beam.youngs_modulus = spec.youngs_modulus;
      beam.shear_modulus = spec.shear_modulus;
      beam.density = spec.density;
      s.beam = beam;
      for (int k = 0; k < 6; ++k) s.damping[k] = spec.damping[k] * total / beam.length;
      s.line = line_index;
      line.elements.push_back(static_cast<int>(b.model.shafts.size()));
      b.model.shafts.push_back(s);
    }
    b.model.shaft_lines.push_back(std::move(line));
  }
}

}  // namespace hygear::io
