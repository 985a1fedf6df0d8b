#pragma once
/// Geodesic distance on a triangle mesh by the heat method of Crane, Weischedel and Wardetzky 2013
/// ("Geodesics in heat"), with the cotangent Laplacian and the gradients of Lawonn 2014 (section 2.5).
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Tunables of HeatGeodesic.
struct HeatGeodesicOptions {
  /// The time step as a multiple m of the squared mean edge length h^2: t = m h^2 (Crane et al. 2013,
  /// section 3.2.4, m = 1; larger is smoother and less accurate). > 0.
  double time_factor = 1;
};

/// Heat placed at one vertex: a point source at a vertex has weight 1; a point on an edge or inside a
/// face is its corners with its linear interpolation weights (surface_curve_heat_sources).
struct HeatSource {
  int vertex = -1;
  double weight = 1;  ///< > 0
};

/// The distances of HeatGeodesic::distance.
struct HeatDistanceResult {
  /// #V distances, mm: the weighted mean over the sources is 0; +infinity on the connected parts of
  /// the mesh (by shared edges) that hold no source.
  Eigen::VectorXd distance;
  /// Triangles whose heat gradient vanished (the heat underflowed to 0, more than about 300 rings
  /// from every source at t = h^2): their direction is unknown and they add nothing to step III.
  /// 0: the result is complete.
  int underflow_faces = 0;
};

/// The heat method factored once for one mesh, solved for any sources (as geometry-central's
/// HeatMethodDistanceSolver): (A - t L_c) u = u_0 (eq. 1 of section 3.2 as one backward Euler step, A
/// the mixed Voronoi vertex areas, L_c = L / 2 the cotangent operator of laplace_beltrami.h, Neumann
/// boundary), X = -grad u / |grad u| per triangle (step II, face_gradients), then the Poisson equation
/// L_c phi = div X (step III, vertex_divergence), phi shifted so that its interpolated value at the
/// sources averages 0 (weighted by the sources' weights). Both matrices are factored in the constructor (Eigen's SimplicialLDLT); each
/// distance() is two back-substitutions and O(#F) work.
class HeatGeodesic {
 public:
  /// Throws InvalidInput for a bad mesh (empty, non-finite, index out of range, degenerate triangle:
  /// see mixed_voronoi_areas) or time_factor not > 0 and finite; SolverError when a factorisation fails.
  /// `mesh` is kept by pointer.
  explicit HeatGeodesic(const TriMesh& mesh, const HeatGeodesicOptions& opts = {});

  /// The distance from the sources (see HeatDistanceResult). Throws InvalidInput for no sources, a
  /// vertex outside the mesh or in no face, or a weight not > 0 and finite.
  HeatDistanceResult distance(const std::vector<HeatSource>& sources) const;

  /// The time step t, mm^2.
  double time() const { return t_; }

 private:
  const TriMesh* mesh_;  ///< not owned; must outlive the solver
  double t_ = 0;
  std::vector<int> component_;  ///< per vertex, its connected part (by edges)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> heat_, poisson_;
};

/// The heat-method distance from the vertices `vertices` (a convenience over HeatGeodesic for one
/// query, each vertex a source of weight 1): the distances of HeatDistanceResult. Throws as HeatGeodesic.
HeatDistanceResult heat_geodesic_distance(const TriMesh& mesh, const std::vector<int>& vertices, const HeatGeodesicOptions& opts = {});

}  // namespace unfurl
