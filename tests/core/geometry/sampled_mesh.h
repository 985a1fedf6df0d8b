#pragma once
/// Welded meshes of the built-in parametric surfaces with each vertex's (u, v), the exact curvature
/// there (fundamental_forms.h), and a parametric jitter, for the geometry/ convergence tests.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/surface/parametric_surface.h"

namespace unfurl::test {

struct SampledMesh {
  TriMesh mesh;
  SurfacePtr surface;
  MatrixX2d param;        ///< #V x 2, (u, v) of each welded vertex
  double du = 0, dv = 0;  ///< grid steps
};

/// grid_to_mesh(sample_grid(s, nu, nv)) with the parameters of each welded vertex.
SampledMesh sample_mesh(const SurfacePtr& s, int nu, int nv);

/// Moves every vertex that is a single grid point strictly inside the grid (not on a seam, pole or
/// boundary) to x(u + a du, v + b dv) with a, b uniform in [-fraction, fraction] (seeded mt19937):
/// the vertex slides along the surface, to first order in the tangent plane, and stays exactly on
/// it, so the exact curvature at the new (u, v) is known. Updates param.
void jitter_parameters(SampledMesh& m, double fraction, unsigned seed);

/// Exact K, H, k1 >= k2 at each vertex (#V each), signs of fundamental_forms.h.
struct ExactCurvature {
  Eigen::VectorXd K, H, k1, k2;
};
ExactCurvature exact_curvature(const SampledMesh& m);

/// Vertices whose (u, v) satisfy keep.
std::vector<int> select_vertices(const SampledMesh& m, const std::function<bool(double u, double v)>& keep);

/// Largest |a_i - b_i| over the selected vertices.
double max_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<int>& sel);

}  // namespace unfurl::test
