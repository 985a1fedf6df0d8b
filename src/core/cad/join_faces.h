#pragma once
/// Faces of a CAD model joined into one mesh piece: each face's mesh (face_mesh.h) welded to its
/// neighbours along the edges they share, so that a mesh method flattens them as one piece with no
/// seam along those edges. The faces are joined along a spanning tree of their shared edges
/// (breadth-first from the group's first face, the longest edge between two faces): one edge per
/// pair, so a cylinder of two half faces (sharing two edges) opens into one rectangle and a box of six
/// faces into a cross; the shared edges left out of the tree stay seams. Along each welded edge the
/// two faces' boundary vertices are matched by the edge's parameter: a vertex of one side within the
/// weld tolerance of one of the other side is the same vertex, any other is inserted into the other
/// side's boundary (its triangle split into a fan), so both sides end with the same vertices at the
/// same points of the 3D edge.
#include <string>
#include <utility>
#include <vector>

#include "core/cad/cad_model.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct JoinFacesOptions {
  std::pair<int, int> grid{65, 65};  ///< nu x nv samples of every face's (u,v) box (face_grid.h)
};

struct JoinedFaces {
  /// The welded mesh of the faces, mm, oriented as the faces (x_u x x_v out of the solid), no UV.
  TriMesh mesh;
  std::vector<int> faces;         ///< the model's faces joined, in the group's order
  std::vector<int> joined_edges;  ///< the model edges welded (the spanning tree), in the order joined
  std::vector<int> open_edges;    ///< edges shared by two faces of the group left open: seams inside the piece
  Eigen::VectorXi triangle_face;  ///< #F: the model face of each triangle
  std::vector<int> outside_quads, crossed_quads;  ///< per face of `faces`: its grid's trim counts (face_grid.h)
  int boundary_loops = 0;         ///< of the welded mesh
  int euler_characteristic = 0;   ///< of the welded mesh (a disc: 1)
  /// One piece with one boundary loop and Euler characteristic 1 (what every face of a B-rep is,
  /// unless it has holes or is closed).
  bool disc() const { return boundary_loops == 1 && euler_characteristic == 1; }
};

/// Joins `faces` of `model` (0-based, two or more, each once) into one mesh, each face sampled on
/// `opts.grid`. Throws InvalidInput naming the file and faces for a face outside the model or given
/// twice, a group of fewer than two faces, faces not connected by shared edges (the first face that
/// shares no edge with the others, in one line), an edge along which a face's mesh has no boundary
/// (a grid too coarse to reach it), and a weld that leaves an edge of more than two triangles;
/// whatever sampling a face refuses (sample_face).
JoinedFaces join_faces(const CadModel& model, const std::vector<int>& faces, const JoinFacesOptions& opts = {});

/// The sets of two or more faces of `model` connected by shared edges, each in ascending order, the
/// sets ordered by their first face: what joining "all" faces joins (a face that shares no edge
/// stays alone).
std::vector<std::vector<int>> connected_face_groups(const CadModel& model);

/// "faces 0+1+2": the name of a join in messages and chart names.
std::string join_name(const std::vector<int>& faces);

}  // namespace unfurl
