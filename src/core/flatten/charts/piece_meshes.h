#pragma once
/// A mesh that arrives with a piece id per face (a test mesh, an imported atlas), cut into meshes of
/// their own with maps back to the whole mesh's rows. A method's result never needs this: it carries
/// its charts (charts/chart.h) from the start.
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

/// One piece of a Flattening with local indices.
struct PieceMesh {
  int piece = 0;              ///< the piece id (Flattening::piece)
  TriMesh mesh;               ///< the piece's vertices, faces, UVs and FUV, renumbered from 0
  std::vector<int> vertices;  ///< local vertex -> row of Flattening::mesh.V (ascending)
  std::vector<int> faces;     ///< local face -> row of Flattening::mesh.F (ascending)
  std::vector<int> uvs;       ///< local UV -> row of Flattening::mesh.UV (ascending; empty without UVs)
};

/// Splits `flat` into one PieceMesh per piece id 0..num_pieces-1, in id order (a piece without
/// faces gives an empty mesh). Throws InvalidInput when flat.piece does not have one id in
/// 0..num_pieces-1 per face, or a face index leaves V or UV.
std::vector<PieceMesh> split_pieces(const Flattening& flat);

/// True when `a` and `b` have the same triangles: the same vertices (rows of the whole mesh's V, and
/// their positions), the same local F and FUV and as many UVs; their UV values may differ. Row
/// numbers of faces and UVs in the whole mesh are not compared: they move when an earlier piece
/// grows or shrinks.
bool same_triangles(const PieceMesh& a, const PieceMesh& b);

/// When `b`'s UVs are `a`'s moved by one translation t (each coordinate within `tol`, mm) and the
/// pieces have the same triangles, returns true and sets `t`; else false.
bool translated_copy(const PieceMesh& a, const PieceMesh& b, double tol, Eigen::Vector2d& t);

}  // namespace unfurl
