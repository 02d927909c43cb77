#pragma once
// The CSG primitives as parameter records, and their meshes, following OpenSCAD's geometry
// exactly (same vertex positions for the same parameters).

#include <cstdint>
#include <vector>

#include "coons/kernel/math.h"
#include "coons/kernel/mesh.h"
#include "coons/kernel/result.h"
#include "coons/tessellate/fragments.h"

namespace coons::tessellate {

/// cube(size, center): a box from the origin (or centred on it).
struct CubeSpec {
  kernel::Vec3 size{1.0};
  bool center = false;
  bool operator==(const CubeSpec&) const = default;
};

/// sphere(r) with OpenSCAD's fragment rules.
struct SphereSpec {
  double radius = 1.0;
  Fragments fragments;
  bool operator==(const SphereSpec&) const = default;
};

/// cylinder(h, r1, r2, center): a frustum along +z; a zero radius makes a cone apex.
struct CylinderSpec {
  double height = 1.0;
  double r1 = 1.0;
  double r2 = 1.0;
  bool center = false;
  Fragments fragments;
  bool operator==(const CylinderSpec&) const = default;
};

/// torus(r1 = major radius, r2 = minor radius) around the z axis, centred at the origin
/// (a Coons extension: OpenSCAD has no torus). The ring count around z comes from
/// FragmentCount(r1 + r2), the count around the tube from FragmentCount(r2).
struct TorusSpec {
  double majorRadius = 2.0;
  double minorRadius = 1.0;
  Fragments fragments;
  bool operator==(const TorusSpec&) const = default;
};

/// polyhedron(points, faces): faces are index loops, clockwise seen from outside
/// (OpenSCAD's convention).
struct PolyhedronSpec {
  std::vector<kernel::Vec3> points;
  std::vector<std::vector<std::uint32_t>> faces;
  bool operator==(const PolyhedronSpec&) const = default;
};

/// Checks the parameters. Sizes must be finite and >= 0 (a zero size gives an empty solid, as
/// in OpenSCAD); polyhedron indices must be in range and points finite.
/// Errors: kInvalidArgument naming the rule and the value, e.g.
/// "sphere radius must be >= 0 (got -2.5)".
Status Validate(const CubeSpec& s);
Status Validate(const SphereSpec& s);
Status Validate(const CylinderSpec& s);
Status Validate(const PolyhedronSpec& s);
/// Torus: radii finite, minor >= 0, and minor < major (a horn or spindle torus would
/// intersect itself).
Status Validate(const TorusSpec& s);

/// Vertices and triangles of a primitive's mesh, from its parameters alone.
struct MeshSize {
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
};

/// What the mesh functions below make for these parameters, computed in 64 bits without
/// building anything (so that callers can refuse a primitive too big to build): exact for
/// cube, sphere, cylinder and torus, an upper bound for a polyhedron (faces with repeated
/// points triangulate to fewer). Precondition: the parameters are valid (see Validate).
MeshSize EstimateMeshSize(const CubeSpec& s);
MeshSize EstimateMeshSize(const SphereSpec& s);
MeshSize EstimateMeshSize(const CylinderSpec& s);
MeshSize EstimateMeshSize(const PolyhedronSpec& s);
MeshSize EstimateMeshSize(const TorusSpec& s);

/// The meshes: closed, outward (CCW from outside), vertices shared. Each validates first and
/// returns its error. Zero-size primitives give an empty mesh.
/// A sphere or torus with more vertices than a mesh's 32-bit indices address gives
/// kUnsupported (e.g. "sphere with 1000000 fragments would have 500000000000 vertices, more
/// than 32-bit mesh indices address"); callers bound the size well below that with
/// EstimateMeshSize.
/// Cube: 8 vertices, 12 triangles.
Result<kernel::Mesh> CubeMesh(const CubeSpec& s);
/// Sphere: n = FragmentCount(r) vertices on each of (n+1)/2 rings at polar angles
/// 180(i+0.5)/rings, flat n-gon caps, no pole vertices.
Result<kernel::Mesh> SphereMesh(const SphereSpec& s);
/// Cylinder: n = FragmentCount(max(r1, r2)); 2n vertices, or n+1 with one radius zero.
Result<kernel::Mesh> CylinderMesh(const CylinderSpec& s);
/// Torus: n = FragmentCount(r1 + r2) rings of m = FragmentCount(r2) vertices, n*m quads
/// split into triangles; genus 1. A zero minor radius gives an empty mesh.
Result<kernel::Mesh> TorusMesh(const TorusSpec& s);
/// Polyhedron: faces reversed to CCW and triangulated (concave and non-planar faces by ear
/// clipping). If the face windings of a closed input disagree they are made consistent from
/// the first face, and a closed result with negative volume is turned inside out, as OpenSCAD
/// repairs such input. Coincident points are not merged.
Result<kernel::Mesh> PolyhedronMesh(const PolyhedronSpec& s);

}  // namespace coons::tessellate
