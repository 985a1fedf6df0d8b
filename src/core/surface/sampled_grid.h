#pragma once
/// The regular grid M_ij of surface samples along isoparametrics (Bennis et al. 1991,
/// section 2): i indexes u (the curves C_i.), j indexes v (the curves C_.j). Points and normals are
/// stored row-major in contiguous arrays, row k = i * nv + j. Both ends of each parameter range are
/// sampled, so a periodic surface repeats its seam (row i = nu-1 coincides with row 0).
#include <Eigen/Core>
#include <string>

#include "core/mesh/tri_mesh.h"
#include "core/surface/parametric_surface.h"

namespace unfurl {

struct SampledGrid {
  int nu = 0, nv = 0;
  Eigen::VectorXd u, v;  ///< parameter values, #nu and #nv
  MatrixX3d M;           ///< nu*nv x 3 points M_ij, mm
  MatrixX3d N;           ///< nu*nv x 3 unit normals n_ij (limits at parametric singularities)
  ParamDomain domain;
  std::string surface_name;

  int index(int i, int j) const { return i * nv + j; }
  Eigen::Vector3d point(int i, int j) const { return M.row(index(i, j)).transpose(); }
  Eigen::Vector3d normal(int i, int j) const { return N.row(index(i, j)).transpose(); }
};

/// Samples s on an nu x nv grid, uniform in each parameter over the whole domain.
/// Throws InvalidInput if nu or nv < 2 or above 20000, or if a sample is not finite.
SampledGrid sample_grid(const ParametricSurface& s, int nu, int nv);

/// Distance below which two samples count as the same point: 1e-9 of the grid's bounding-box
/// diagonal (at least 1e-9 mm). Used for welding, collapsed rows and zero-length chords.
double coincidence_tolerance(const SampledGrid& g);

/// Triangles of the grid, section 2.1 of the first seed: each quad {M_i-1j-1, M_i-1j, M_ij-1, M_ij}
/// splits into {M_i-1j-1, M_ij-1, M_i-1j} and {M_i-1j, M_ij-1, M_ij}, indices into the grid rows.
/// Orientation follows x_u x x_v. Triangles with two coincident corners (a row collapsed onto a
/// pole) are left out, so every returned triangle has positive area. #F x 3.
MatrixX3i triangulate_grid(const SampledGrid& g);

/// Number of triangles triangulate_grid returns without collapsed rows: 2 (nu-1)(nv-1).
inline int grid_triangle_count(int nu, int nv) { return 2 * (nu - 1) * (nv - 1); }

/// The grid as a TriMesh: coincident samples (periodic seams, poles, collapsed ends) welded into one
/// vertex, faces from triangulate_grid, and per-corner UVs that keep one UV per grid point
/// (UV row = grid row), so seams appear as split UVs. `UV` is taken from the caller (#nu*nv x 2);
/// pass an empty matrix for a mesh without UVs.
TriMesh grid_to_mesh(const SampledGrid& g, const MatrixX2d& UV = {});

/// For each grid row, the index of the welded vertex it maps to in grid_to_mesh (nu*nv).
Eigen::VectorXi grid_weld_map(const SampledGrid& g);

}  // namespace unfurl
