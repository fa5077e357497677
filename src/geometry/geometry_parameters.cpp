// The `Geometry` list: one sublist per shape, named by the user, with its `type` and the
// parameters of that type (the others keep their defaults and are not read).
#include "geometry/geometry_parameters.hpp"

#include <sstream>

#include "core/error.hpp"
#include "input/user_names.hpp"

namespace pbxshock {

namespace {
constexpr Real pi = 3.14159265358979323846;

const std::vector<std::pair<std::string, ShapeOpKind>>& shape_types() {
  static const std::vector<std::pair<std::string, ShapeOpKind>> types = {
      {"half_plane", ShapeOpKind::half_plane}, {"rectangle", ShapeOpKind::rectangle},
      {"circle", ShapeOpKind::circle},         {"polygon", ShapeOpKind::polygon},
      {"v_notch", ShapeOpKind::wedge},         {"union", ShapeOpKind::union_of},
      {"intersection", ShapeOpKind::intersection_of}, {"difference", ShapeOpKind::difference_of}};
  return types;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\n\r"), b = s.find_last_not_of(" \t\n\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(trimmed(part));
  return parts;
}

std::vector<std::array<Real, 2>> parse_vertices(const std::string& text, const std::string& at) {
  std::vector<std::array<Real, 2>> v;
  for (const std::string& pair : split(text, ';')) {
    std::istringstream in(pair);
    Real x, y;
    std::string rest;
    if (!(in >> x >> y) || (in >> rest) || !std::isfinite(x) || !std::isfinite(y))
      throw InputError(at + "vertices: expected \"x y\" pairs separated by ';' (m), but \"" + pair + "\" is not one");
    v.push_back({x, y});
  }
  return v;
}
}  // namespace

ListSpec geometry_parameters() {
  std::vector<std::string> names;
  for (const auto& t : shape_types()) names.push_back(t.first);
  auto shape = std::make_shared<ListSpec>();
  shape->name = "<shape name>";
  shape->doc = "A shape, named by the user. Shapes are planar (x, y) and extruded along z in 3D. Each type reads "
               "only its own parameters: half_plane (x, y, normal_x, normal_y), rectangle (x_low, y_low, x_high, "
               "y_high), circle (x, y, radius), polygon (vertices), v_notch (x, y, axis_x, axis_y, opening_angle, "
               "rounding_radius), union / intersection / difference (of).";
  shape->choice("type", "circle", names, "What the shape is.")
      .real("x", 0, "m", "half_plane: a point on its boundary line; circle: the centre; v_notch: the apex.")
      .real("y", 0, "m", "As x, the y coordinate.")
      .real("normal_x", 0, "", "half_plane: the outward normal, x (need not be a unit vector; the inside is "
                               "where (point - (x, y)) . normal <= 0).")
      .real("normal_y", 1, "", "half_plane: the outward normal, y.")
      .real("radius", 0, "m", "circle: the radius (> 0).", 0)
      .real("x_low", 0, "m", "rectangle: lower x.")
      .real("y_low", 0, "m", "rectangle: lower y.")
      .real("x_high", 0, "m", "rectangle: upper x (> x_low).")
      .real("y_high", 0, "m", "rectangle: upper y (> y_low).")
      .text("vertices", "", "polygon: at least 3 vertices \"x y; x y; x y\" (m), in either order, no edge "
                            "crossing another.")
      .real("axis_x", 0, "", "v_notch: the direction in which the notch opens, x (need not be a unit vector).")
      .real("axis_y", 1, "", "v_notch: the direction in which the notch opens, y.")
      .real("opening_angle", 90, "degree", "v_notch: the full opening angle of the notch.", 0, 180, true, true)
      .real("rounding_radius", 0, "m", "v_notch: radius of the circular arc that rounds the apex, tangent to both "
                                       "edges (0: sharp).", 0)
      .text("of", "", "union, intersection, difference: the names of at least two other shapes, separated by ',' or spaces; "
                      "a difference is the first less all the others.");
  ListSpec g;
  g.name = "Geometry";
  g.doc = "Named shapes from which materials' initial levelsets (signed distances, positive inside) are built. The "
          "distance is exact, corners of unions, intersections and differences included.";
  g.item = shape;
  return g;
}

ShapeSet read_geometry(const Teuchos::ParameterList& geometry) {
  std::vector<ShapeDefinition> shapes;
  for (auto it = geometry.begin(); it != geometry.end(); ++it) {
    const std::string name = geometry.name(it);
    const auto& q = geometry.sublist(name);
    const std::string at = "Geometry/" + name + "/";
    check_user_name(name, "Geometry/" + name, "shape");
    ShapeDefinition s;
    s.name = name;
    const std::string type = q.get<std::string>("type");
    for (const auto& t : shape_types())
      if (t.first == type) s.kind = t.second;
    s.point[0] = q.get<double>("x");
    s.point[1] = q.get<double>("y");
    if (s.kind == ShapeOpKind::half_plane) {
      s.direction[0] = q.get<double>("normal_x");
      s.direction[1] = q.get<double>("normal_y");
    } else {
      s.direction[0] = q.get<double>("axis_x");
      s.direction[1] = q.get<double>("axis_y");
    }
    s.radius = q.get<double>("radius");
    const char* box[4] = {"x_low", "y_low", "x_high", "y_high"};
    for (int n = 0; n < 4; ++n) s.box[n] = q.get<double>(box[n]);
    if (s.kind == ShapeOpKind::polygon) s.vertices = parse_vertices(q.get<std::string>("vertices"), at);
    s.opening_angle = q.get<double>("opening_angle") * pi / 180;
    s.rounding_radius = q.get<double>("rounding_radius");
    if (s.kind >= ShapeOpKind::union_of)
      s.operands = name_list(q.get<std::string>("of"));
    shapes.push_back(s);
  }
  return ShapeSet(std::move(shapes), "Geometry");
}

}  // namespace pbxshock
