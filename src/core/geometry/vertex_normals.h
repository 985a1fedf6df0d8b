#pragma once
/// Unit vertex normals of a triangle mesh: the normals n_i that the shape-operator estimate of
/// Algorithm 1 differentiates (Lawonn, section 2.5), and the smooth normals the renderer shades with.
#include <Eigen/Core>
#include <span>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// How the faces around a vertex weigh in its normal.
enum class NormalWeighting {
  /// Max (1999): each incident face adds (e1 x e2) / (|e1|^2 |e2|^2) for its two edges e1, e2 from
  /// the vertex, which is exact for vertices sampled on a sphere. Needs non-degenerate triangles.
  max,
  /// Area: each incident face adds (b - a) x (c - a), twice its area times its unit normal. Degenerate
  /// triangles add nothing.
  area,
};

/// Tunables of vertex_normals.
struct VertexNormalsOptions {
  NormalWeighting weighting = NormalWeighting::max;  ///< how incident faces weigh
  /// The row given to a vertex whose weighted sum vanishes (in no face, or only in degenerate faces).
  Eigen::Vector3d fallback = Eigen::Vector3d::Zero();
};

/// Unit vertex normals (#V x 3): the weighted sum of the incident faces' normals (opts.weighting),
/// normalised; opts.fallback where that sum vanishes. Oriented like the faces (counter-clockwise faces
/// seen from outside give outward normals). Throws InvalidInput for an index out of range or
/// non-finite coordinates; with NormalWeighting::max also for an empty mesh or a degenerate triangle.
MatrixX3d vertex_normals(const TriMesh& mesh, const VertexNormalsOptions& opts = {});

/// The normal of vertex v alone, from `faces`, the faces of mesh.F around v in ascending order: row v
/// of vertex_normals(mesh, opts), bit for bit, when `faces` holds all of them. For callers that move a
/// few vertices and keep their own vertex-to-face lists. Checks nothing: v, the faces and their indices
/// must be in range.
Eigen::Vector3d vertex_normal(const TriMesh& mesh, int v, std::span<const int> faces,
                              const VertexNormalsOptions& opts = {});

}  // namespace unfurl
