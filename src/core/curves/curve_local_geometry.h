#pragma once
/// The local geometry a surface curve's points see on the mesh, shared by the curvature measure
/// (curve_turning.h) and the smoothing (smooth_surface_curve.h): the faces a point lies in, the fan of
/// faces around a vertex with its angles, and a point's angular position in that fan.
#include <Eigen/Core>
#include <vector>

#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl::curve_geometry {

/// The faces around vertex w in counter-clockwise order: face k lies between spokes w-spoke[k] and
/// w-spoke[k+1] (spoke[m] is spoke[0] when closed) with angle[k] at w; cum[k] is the sum of the angles
/// of faces 0..k-1, total their sum. Open at a boundary vertex (spoke.size() == face.size() + 1).
struct VertexFan {
  std::vector<int> spoke, face;
  std::vector<double> angle, cum;
  double total = 0;
  bool closed = false;
};

/// The fan of vertex w in g (empty when w has no face). Where the faces around w do not form one fan
/// (a non-manifold or pinched vertex) it is the fan of the first face found.
VertexFan vertex_fan(const MeshGraph& g, int w);

/// The faces holding p, sorted: a vertex's faces, an edge's one or two faces, the face of a face point.
void faces_of(const MeshGraph& g, const SurfacePoint& p, std::vector<int>& out);

/// Whether face f holds p (has p's vertex, both ends of p's edge, or is p's face).
bool holds(const TriMesh& mesh, int f, const SurfacePoint& p);

/// A face holding both p and q (-1 when none).
int common_face(const MeshGraph& g, const SurfacePoint& p, const SurfacePoint& q);

/// Whether one face holds a, b and c.
bool share_face(const MeshGraph& g, const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c);

/// The angular position in [0, fan.total) about w of the point x lying in a face of the fan: the angle
/// from spoke 0 across the faces. NaN when x is at w or in no face of the fan (`faces` are x's faces).
double fan_position(const TriMesh& mesh, int w, const VertexFan& fan, const Eigen::Vector3d& x, const std::vector<int>& faces);

/// The angle of the wedge from position a to position c about the fan's vertex: counter-clockwise
/// (`ccw`) or clockwise; infinity when the wedge would cross the boundary of an open fan.
double wedge_angle(const VertexFan& fan, double a, double c, bool ccw);

}  // namespace unfurl::curve_geometry
