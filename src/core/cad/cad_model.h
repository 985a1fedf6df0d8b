#pragma once
/// The faces and edges of a CAD model (STEP or IGES, read through Open CASCADE by read_cad_model.h),
/// held without any Open CASCADE type: each face is a ParametricSurface on its own (u,v) bounding box
/// with exact first and second derivatives, a trim test in (u,v) and its boundary as 3D polylines;
/// each edge shared by two faces is a seam, sampled in 3D with its exact length.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/surface/parametric_surface.h"

namespace unfurl {

/// One edge of a face's boundary: its id in the model (CadModel::edges when shared, else -1 for
/// a boundary edge of one face), and its 3D points in the edge's own direction (#n x 3, mm).
struct CadBoundaryEdge {
  int model_edge = -1;
  MatrixX3d points;
};

/// One face of the model.
struct CadFace {
  int index = 0;         ///< 0-based, in the order the file's shapes list them
  std::string kind;      ///< the surface type: "plane", "cylinder", "cone", "sphere", "torus", "B-spline", ...
  /// The face's surface on the (u,v) bounding box of the face (mm), oriented so that x_u x x_v points
  /// out of the solid (to the side the face's orientation says): Open CASCADE's surface, or for a
  /// reversed face the same with u mirrored (mirrored_surface.h).
  SurfacePtr surface;
  bool reversed = false;  ///< the face is TopAbs_REVERSED: `surface` is Open CASCADE's with u -> u0 + u1 - u
  /// The trim test: whether (u,v) of `surface` lies inside the face or on its boundary (Open
  /// CASCADE's 2D face classifier on the face's wires in (u,v)).
  std::function<bool(double, double)> inside;
  std::vector<CadBoundaryEdge> boundary;  ///< every non-degenerate edge of its wires, the seam edge of a
                                          ///< closed surface left out (it is no outline)
  /// The same edges as curves in (u,v) (their p-curves on the face), #n x 2 each: where a grid edge
  /// crosses the trim (clip_to_trim.h).
  std::vector<MatrixX2d> trim_uv;
};

/// The point of an edge nearest to a given point: its parameter along the edge, from 0 at its first
/// vertex to 1 at its last (the edge curve's own parameter, rescaled), and the distance to it.
struct CadEdgePoint {
  double t = 0;
  double distance_mm = 0;
};

/// An edge shared by two faces of the model: a seam between their charts, or where faces are joined
/// (join_faces.h) the line they are welded along.
struct CadEdge {
  int index = 0;
  std::vector<int> faces;  ///< the faces that share it (two for a seam of a closed shell)
  MatrixX3d points;        ///< samples along it, mm
  double length_mm = 0;    ///< its exact 3D length (arc length of the edge curve)
  double tolerance_mm = 0; ///< how far the faces' boundaries may lie from it (Open CASCADE's edge tolerance)
  /// The point of the exact edge curve nearest to a point (Open CASCADE's extrema, the ends included).
  std::function<CadEdgePoint(const Eigen::Vector3d&)> nearest;
};

struct CadModel {
  std::string path;
  std::vector<CadFace> faces;
  std::vector<CadEdge> edges;  ///< the edges shared by two or more faces
};

}  // namespace unfurl
