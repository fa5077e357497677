// The deck's named shapes (primitives and CSG combinations of them), checked for consistency,
// and what the levelset construction needs of one of them: its postfix inside-test program
// (kernels/levelset/shape_program.hpp) and the boundary curves of the primitives it is made of.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "levelset/boundary_piece.hpp"
#include "levelset/shape_program.hpp"

namespace pbxshock {

// One shape as the deck defines it. Lengths in m, angles in radians.
struct ShapeDefinition {
  std::string name;
  ShapeOpKind kind = ShapeOpKind::circle;
  Real point[2] = {0, 0};       // half-plane: a boundary point; circle: centre; V-notch: apex
  Real direction[2] = {0, 1};   // half-plane: outward normal; V-notch: axis (opening side)
  Real radius = 0;              // circle
  Real box[4] = {0, 0, 0, 0};   // rectangle: x_low, y_low, x_high, y_high
  std::vector<std::array<Real, 2>> vertices;  // polygon
  Real opening_angle = 0;       // V-notch, (0, pi)
  Real rounding_radius = 0;     // V-notch
  std::vector<std::string> operands;  // union, intersection, difference (first less the rest)
};

// A shape's inside test as one flat program, ready to copy to the device.
struct ShapeProgram {
  std::vector<ShapeOp> ops;
  std::vector<Real> vx, vy;
  bool inside(Real x, Real y) const { return program_inside(ops.data(), int(ops.size()), vx.data(), vy.data(), x, y); }
};

// A boundary curve of a primitive, parametrised by t in [0, 1]: a segment from p0 to p1, or
// an arc of centre c and radius r from angle theta0 counter-clockwise by sweep.
struct Curve {
  PieceKind kind = PieceKind::segment;
  Real p0[2] = {0, 0}, p1[2] = {0, 0};
  Real c[2] = {0, 0}, r = 0, theta0 = 0, sweep = 0;
  std::array<Real, 2> at(Real t) const;
  std::array<Real, 2> normal(Real t) const;  // a unit normal (either side)
  Curve part(Real t0, Real t1) const;        // the sub-curve [t0, t1]
  BoundaryPiece piece() const;
};

class ShapeSet {
 public:
  // Checks names (unique, non-empty), operands (defined, no cycles, at least two, at most
  // max_shape_stack deep) and each primitive's parameters; throws InputError naming the shape.
  // `where` prefixes messages ("Geometry").
  ShapeSet(std::vector<ShapeDefinition> shapes, const std::string& where);

  bool has(const std::string& name) const { return index_.count(name) > 0; }
  const std::vector<ShapeDefinition>& shapes() const { return shapes_; }
  ShapeProgram program(const std::string& name) const;
  // The boundary curves of every primitive under `name`; lines and rays are cut `reach` from
  // `centre` (far enough that no point of interest has its nearest boundary point beyond).
  std::vector<Curve> primitive_curves(const std::string& name, const Real centre[2], Real reach) const;

 private:
  void check_primitive(const ShapeDefinition& s) const;
  void check_operands(int node, std::vector<int>& state) const;
  void emit(int node, ShapeProgram& prog) const;
  void collect(int node, const Real centre[2], Real reach, std::vector<Curve>& out) const;

  std::vector<ShapeDefinition> shapes_;
  std::map<std::string, int> index_;
  std::string where_;
};

}  // namespace pbxshock
