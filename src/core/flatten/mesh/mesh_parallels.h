#pragma once
/// What plays the parallel curves and the transversals of the first seed on a triangle mesh (Bennis
/// et al. 1991, sections 2.1 and 3: the curves C_i0+-k grown from the initial curve and the curves
/// across them; docs/bennis_on_meshes.md, "What plays the isoparametrics"). Three rules:
///
/// - **marching** (the default) and **heat**: the parallels are the bands of the geodesic distance d
///   from the initial curve, by fast marching over the free faces (fast_marching.h: exact on the
///   development of a developable mesh for a straight front) or by the heat method (Crane,
///   Weischedel and Wardetzky 2013; heat_geodesic.h, one factorisation per mesh, over the whole
///   surface; smoother: on a 17 x 9 grid of a half cylinder it puts a generator's neighbours 11% too
///   far). Vertex v is in band k = max(1, round(d(v) / h)), the band spacing h the median distance of
///   the curve's off-curve neighbours (on a triangulated grid with a grid curve every such neighbour
///   is one grid step away, so the bands are the grid's curves where those are level sets of d). The
///   transversals are the steepest descent of d along the mesh edges: v's parent is the neighbour u
///   with d(u) < d(v) of largest slope (d(v) - d(u)) / |uv| (the edge that best follows -grad d).
///   Since d strictly falls along every parent chain, the chains end (at the curve, or at a vertex
///   with no lower neighbour, a heat artefact or a spot the cut locus isolates, whose vertex is then
///   placed by unfolding).
/// - **hops**: the combinatorial level sets, the hop distance (edges from the curve over the free
///   faces), with the layered edge distance d(v) = min over neighbours u one hop nearer of
///   d(u) + |uv|; that u is v's parent. Needs no solve, but on anisotropic triangulations a hop ring
///   is not a distance level set.
///
/// Either way d orders the faces within a ring, the curve's vertices are in band 0 with d = 0, and
/// only vertices reached from the curve over the free faces' edges are in a band.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

class HeatGeodesic;

/// Which rule makes the parallels and transversals (see above); the order is the --parallels choices'.
enum class ParallelsRule { Heat, Hops, Marching };

/// The parallels and transversals of one initial curve over the free faces.
struct MeshParallels {
  std::vector<int> band;                     ///< per vertex: 0 on the curve, k >= 1 in parallel k, -1 not reached
  std::vector<double> distance;              ///< per vertex: d, mm (0 on the curve, +inf not reached)
  std::vector<int> parent;                   ///< per vertex: its next vertex down the transversal (-1: none)
  double spacing = 0;                        ///< heat and marching: the band spacing h, mm; hops: 0
  ParallelsRule rule = ParallelsRule::Hops;  ///< the rule that made them (heat falls back to hops, see notes)
  std::vector<std::string> notes;
};

/// The hop rings of the vertex set `curve` over the edges of faces with free_face[f] != 0.
MeshParallels hop_parallels(const MeshGraph& g, const std::vector<int>& curve,
                            const std::vector<unsigned char>& free_face);

/// The bands and steepest-descent transversals of the distance `d` (#V, from the curve: its values on
/// the curve are taken as 0, non-finite values as not reached) over the free faces' edges; `rule` of
/// the result is Heat (ParallelsMaker sets Marching for fast-marching distances).
MeshParallels distance_parallels(const MeshGraph& g, const std::vector<int>& curve,
                                 const std::vector<unsigned char>& free_face, const Eigen::VectorXd& d);

/// Makes the parallels of curves on one mesh by a rule; for heat, the heat method's two matrices are
/// factored at the first call and kept for the next curves (a new mesh is factored anew). Where the
/// heat method cannot run (a degenerate triangle, a failed factorisation) or its heat underflows
/// before the free region's end, the hop rings are used with a note saying why.
class ParallelsMaker {
 public:
  explicit ParallelsMaker(ParallelsRule rule = ParallelsRule::Marching) : rule_(rule) {}

  /// The distance bands (distance_parallels) of a given distance: `distance(g, curve)` returns #V
  /// distances from the vertex set `curve`.
  using DistanceFn = std::function<Eigen::VectorXd(const MeshGraph&, const std::vector<int>&)>;
  explicit ParallelsMaker(DistanceFn distance) : rule_(ParallelsRule::Heat), distance_(std::move(distance)) {}

  /// The parallels of the vertex set `curve` (vertices checked by the caller) over the free faces.
  MeshParallels operator()(const MeshGraph& g, const std::vector<int>& curve,
                           const std::vector<unsigned char>& free_face) const;

  ParallelsRule rule() const { return rule_; }

 private:
  ParallelsRule rule_;
  DistanceFn distance_;
  mutable const TriMesh* mesh_ = nullptr;  ///< the mesh heat_ was factored for
  mutable std::shared_ptr<const HeatGeodesic> heat_;
  mutable std::string heat_error_;  ///< why the heat method cannot run on mesh_ (empty: it can)
};

}  // namespace unfurl
