#pragma once
/// Growing charts that stay topological discs, one triangle at a time: the region growing of
/// D-Charts (Julius, Kraevoy and Sheffer 2005, section 4) and of xatlas' chart builder, with the disc
/// test of Lévy, Petitjean, Ray and Maillot 2002 (section 5: charts grown so that each stays
/// homeomorphic to a disc). A region R that is a disc stays one when a triangle t is added that shares
/// with R's boundary either one edge, its third vertex not in R, or two edges (which meet at a vertex
/// of R's boundary); a triangle sharing three edges, or one edge and touching R at its third vertex,
/// would close a sphere, make a hole or pinch R, and is not added. A chart crosses only manifold
/// edges whose two triangles run along them in opposite directions (ChartAdjacency): boundary,
/// non-manifold edges (three or more triangles) and orientation conflicts are always seams, so a
/// chart is a manifold, consistently oriented disc whatever the input around it.
#include <limits>
#include <vector>

#include "core/mesh/topology.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// What region growing reads of a mesh: its edges, the neighbour a chart may reach across each side,
/// and each triangle's unit normal, area and centroid.
struct ChartAdjacency {
  EdgeTopology topo;
  /// #F x 3: the triangle across side k (corner k to k+1) of face f when that edge has exactly two
  /// sides running in opposite directions; -1 otherwise (boundary, non-manifold, same direction, or a
  /// side whose two corners are one vertex).
  MatrixX3i neighbour;
  MatrixX3d normal;            ///< #F x 3 unit normals (0 for zero-area triangles)
  MatrixX3d centroid;          ///< #F x 3
  std::vector<double> area;    ///< #F, mm^2
  std::vector<char> joinable;  ///< #F: 1 unless the face repeats a vertex (then it is a chart of its own)
};

/// Builds ChartAdjacency in O(#F) (edge_topology). Throws InvalidInput if a face index is out of range.
ChartAdjacency chart_adjacency(const TriMesh& mesh);

/// Tunables of grow_disc.
struct DiscGrowOptions {
  enum class Cost {
    Flatness,  ///< 1 - n_t . N_R (N_R: the region's mean normal) + compactness: D-Charts' planarity and compactness
    Distance   ///< distance of t's centroid from the seed's: round regions for splitting
  };
  Cost cost = Cost::Flatness;
  /// Flatness: a triangle joins only while its normal is within this angle (radians) of the region's
  /// mean normal (the normal cone of xatlas and D-Charts' planarity bound).
  double max_normal_angle = std::numeric_limits<double>::infinity();
  double compactness = 0.25;  ///< Flatness: weight of distance from the seed / equal-area radius
  double max_area = std::numeric_limits<double>::infinity();  ///< stop once the region's area reaches this
  int max_faces = std::numeric_limits<int>::max();            ///< stop once the region has this many faces
};

/// Reusable per-vertex and per-edge counters of grow_disc (sized on first use, left all zero).
struct DiscGrowScratch {
  std::vector<int> vertex_faces, edge_faces;
};

/// Grows one disc from `seed` over the faces f with label[f] == free_label (seed among them),
/// cheapest triangle first, each kept only when the region stays a disc (see above); writes `region`
/// into label of every face it takes and returns them in the order taken (seed first). A face that
/// is not joinable stays a region of one triangle. O(k log k) for k faces looked at.
std::vector<int> grow_disc(const ChartAdjacency& adj, const TriMesh& mesh, int seed, std::vector<int>& label,
                           int free_label, int region, const DiscGrowOptions& opts, DiscGrowScratch& scratch);

/// Covers every face of `faces` (all with label[f] == free_label) by discs grown one after another:
/// the first from `seeds` in order (skipping seeds already taken), then from the first face of
/// `faces` still free, until none is. Regions get labels first_region, first_region + 1, ...;
/// returns them, each as its faces.
std::vector<std::vector<int>> cover_by_discs(const ChartAdjacency& adj, const TriMesh& mesh,
                                             const std::vector<int>& faces, const std::vector<int>& seeds,
                                             std::vector<int>& label, int free_label, int first_region,
                                             const std::vector<DiscGrowOptions>& opts_per_seed,
                                             const DiscGrowOptions& rest_opts, DiscGrowScratch& scratch);

}  // namespace unfurl
