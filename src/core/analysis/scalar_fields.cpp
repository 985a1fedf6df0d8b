#include "core/analysis/scalar_fields.h"

#include <cmath>
#include <limits>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/geometry/mesh_curvature.h"
#include "core/geometry/shape_operator.h"
#include "core/surface/fundamental_forms.h"

namespace unfurl {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per-triangle values from d_p, d_q (Azariadis and Sapidis 2005, eqs. 33-34), NaN where degenerate.
template <class F>
Eigen::VectorXd per_triangle(const AffineDistortion& d, F value) {
  Eigen::VectorXd out(d.dp.size());
  for (Eigen::Index t = 0; t < d.dp.size(); ++t) out[t] = d.flag[t] == 2 ? kNaN : value(d.dp[t], d.dq[t], t);
  return out;
}

// A vertex field of the exact surface at the grid points, moved onto the welded mesh vertices.
template <class F>
Eigen::VectorXd per_grid_vertex(const FieldSource& src, const std::string& name, F value) {
  if (!src.grid || !src.surface)
    throw InvalidInput(error_message("field " + name, "needs a built-in parametric surface (exact fundamental forms)"));
  const SampledGrid& g = *src.grid;
  const Eigen::VectorXi weld = grid_weld_map(g);
  if (weld.maxCoeff() + 1 != src.flat->source_V.rows())
    throw InvalidInput(error_message("field " + name, "the mesh is not the welded grid of the surface"));
  Eigen::VectorXd out(src.flat->source_V.rows());
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) out[weld[g.index(i, j)]] = value(fundamental_forms(*src.surface, g.u[i], g.v[j]));
  return out;
}

double class_value(PointClass c) {
  switch (c) {
    case PointClass::Elliptic:
      return 1;
    case PointClass::Hyperbolic:
      return -1;
    case PointClass::Parabolic:
    case PointClass::Flat:
      return 0;
  }
  return kNaN;
}

// Relative tolerance of the point class on meshes: the estimates carry discretisation error.
constexpr double kMeshParabolicTolerance = 0.05;

// Vertex fields: exact from the surface's fundamental forms when the flattening came from a
// sampled surface, else the discrete estimates of src/core/geometry (NaN on boundary vertices).
Eigen::VectorXd vertex_field(const std::string& name, const FieldSource& src) {
  if (src.grid && src.surface) {
    if (name == "gauss")
      return per_grid_vertex(src, name, [](const FundamentalForms& f) { return gaussian_curvature(f); });
    if (name == "mean") return per_grid_vertex(src, name, [](const FundamentalForms& f) { return mean_curvature(f); });
    if (name == "k1")
      return per_grid_vertex(src, name, [](const FundamentalForms& f) { return principal_curvatures(f)[0]; });
    if (name == "k2")
      return per_grid_vertex(src, name, [](const FundamentalForms& f) { return principal_curvatures(f)[1]; });
    return per_grid_vertex(src, name, [](const FundamentalForms& f) { return class_value(classify_point(f)); });
  }
  return mesh_vertex_field(name, assembled_mesh(*src.flat));
}
}  // namespace

Eigen::VectorXd mesh_vertex_field(const std::string& name, const TriMesh& m) {
  const FieldInfo& info = find_field(name);
  if (info.location != FieldLocation::vertex)
    throw InvalidInput(error_message("field " + name, "is not a vertex field"));
  Eigen::VectorXd out;
  std::vector<bool> boundary;
  if (name == "gauss" || name == "mean") {
    MeshCurvatureResult c = mesh_curvature(m);
    out = name == "gauss" ? c.K : c.H;
    boundary = std::move(c.boundary);
  } else {
    const ShapeOperatorResult c = shape_operator(m);
    boundary = c.boundary;
    out.resize(m.num_vertices());
    for (int v = 0; v < m.num_vertices(); ++v) {
      const double k1 = c.k1[v], k2 = c.k2[v];
      if (name == "k1")
        out[v] = k1;
      else if (name == "k2")
        out[v] = k2;
      else {
        const double kmax = std::max(std::abs(k1), std::abs(k2)), kmin = std::min(std::abs(k1), std::abs(k2));
        out[v] = !(kmax > 0) || kmin <= kMeshParabolicTolerance * kmax ? 0.0 : (k1 * k2 > 0 ? 1.0 : -1.0);
      }
    }
  }
  for (int v = 0; v < m.num_vertices(); ++v)
    if (boundary[static_cast<size_t>(v)]) out[v] = kNaN;
  return out;
}

std::vector<std::string> isoline_field_names() {
  std::vector<std::string> out = {kDistanceField};
  for (const FieldInfo& f : scalar_fields())
    if (f.location == FieldLocation::vertex) out.push_back(f.name);
  return out;
}

const char* colormap_name(FieldColormap c) { return c == FieldColormap::diverging ? "diverging" : "viridis"; }

const std::vector<FieldInfo>& scalar_fields() {
  using L = FieldLocation;
  using C = FieldColormap;
  static const std::vector<FieldInfo> fields = {
      {"conformal",
       L::face,
       "[1, inf), 1 = angles kept",
       C::viridis,
       "conformal",
       "d_p / d_q of the triangle's affine map (Azariadis eqs. 33-34)",
       {},
       1.0,
       false,
       {}},
      {"area",
       L::face,
       "(-inf, inf), 0 = area kept",
       C::diverging,
       "log2 area",
       "log2(d_p d_q): flat area over surface area, in octaves",
       {},
       std::nullopt,
       false,
       {}},
      {"isometric",
       L::face,
       "[1, inf), 1 = isometry",
       C::viridis,
       "isometric",
       "max(d_p, 1 / d_q)",
       {},
       1.0,
       false,
       {}},
      {"dp",
       L::face,
       "(0, inf), 1 = no stretch",
       C::viridis,
       "dp",
       "largest singular value d_p (eq. 33)",
       {},
       std::nullopt,
       false,
       {}},
      {"dq",
       L::face,
       "(0, inf), 1 = no shrink",
       C::viridis,
       "dq",
       "smallest singular value d_q (eq. 34)",
       {},
       std::nullopt,
       false,
       {}},
      {"symmetric_dirichlet",
       L::face,
       "[4, inf), 4 = isometry",
       C::viridis,
       "sym. Dirichlet",
       "d_p^2 + d_q^2 + d_p^-2 + d_q^-2",
       {},
       4.0,
       false,
       {}},
      {"edge_error",
       L::face,
       "[0, inf), 0 = lengths kept",
       C::viridis,
       "edge error",
       "largest relative length error | |ab| - |AB| | / |AB| of the triangle's three edges",
       {},
       0.0,
       false,
       {}},
      {"flipped",
       L::face,
       "0 or 1",
       C::viridis,
       "flipped",
       "1 where the flat triangle is mirrored (det < 0)",
       std::pair{0.0, 1.0},
       std::nullopt,
       true,
       {{0.0, "kept"}, {1.0, "flipped"}}},
      {"piece",
       L::face,
       "0 .. pieces - 1",
       C::viridis,
       "piece",
       "index of the flat piece holding the triangle",
       {},
       std::nullopt,
       true,
       {}},
      {"cr",
       L::face,
       "[0, inf), 0 = curve kept",
       C::viridis,
       "curve err",
       "Bennis' error of the curve closing the triangle's strip: Cr (eq. 1) or C(C_i.) (relax, section 4.1)",
       {},
       0.0,
       false,
       {}},
      {"gauss",
       L::vertex,
       "(-inf, inf) 1/mm^2, 0 = developable",
       C::diverging,
       "K 1/mm2",
       "Gaussian curvature: exact K = (LN - M^2) / (EG - F^2) (Azariadis eq. 8) on a built-in or formula surface, "
       "else the angle defect over the mixed Voronoi area (Lawonn 2.5); NaN on a mesh boundary",
       {},
       std::nullopt,
       false,
       {}},
      {"mean",
       L::vertex,
       "(-inf, inf) 1/mm",
       C::diverging,
       "H 1/mm",
       "mean curvature: exact H = (EN + GL - 2FM) / (2(EG - F^2)) (eq. 7), else from the cotangent Laplacian",
       {},
       std::nullopt,
       false,
       {}},
      {"k1",
       L::vertex,
       "(-inf, inf) 1/mm",
       C::diverging,
       "k1 1/mm",
       "larger principal curvature: exact (eq. 6), else Algorithm 1 of Lawonn (shape operator)",
       {},
       std::nullopt,
       false,
       {}},
      {"k2",
       L::vertex,
       "(-inf, inf) 1/mm",
       C::diverging,
       "k2 1/mm",
       "smaller principal curvature, as k1",
       {},
       std::nullopt,
       false,
       {}},
      {"point_class",
       L::vertex,
       "-1 hyperbolic, 0 parabolic or flat, 1 elliptic",
       C::diverging,
       "point class",
       "the sign of LN - M^2 (section 2.1; Theorem 1: developable iff 0 everywhere); on a mesh from "
       "Algorithm 1's k1, k2 with min |k| <= 0.05 max |k| counted as parabolic",
       std::pair{-1.0, 1.0},
       std::nullopt,
       true,
       {{-1.0, "hyperbolic"}, {0.0, "parabolic/planar"}, {1.0, "elliptic"}}},
  };
  return fields;
}

const FieldInfo& find_field(const std::string& name) {
  std::string known;
  for (const FieldInfo& f : scalar_fields()) {
    if (f.name == name) return f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw InvalidInput(error_message("field " + name, "unknown field (known: " + known + ")"));
}

std::vector<std::string> available_fields(const FieldSource& src, FieldLocation location) {
  std::vector<std::string> out;
  if (!src.flat) return out;
  const Flattening& f = *src.flat;
  const TriMesh m = assembled_mesh(f);
  for (const FieldInfo& info : scalar_fields()) {
    if (info.location != location) continue;
    const std::string& n = info.name;
    bool ok = false;
    if (info.location == FieldLocation::vertex)
      ok = (src.grid && src.surface) || m.num_faces() > 0;
    else if (n == "cr")
      ok = f.curve_error.size() == m.num_faces() && m.num_faces() > 0;
    else if (n == "piece")
      ok = true;
    else
      ok = m.has_uv();
    if (ok) out.push_back(n);
  }
  return out;
}

Eigen::VectorXd compute_field(const std::string& name, const FieldSource& src) {
  const FieldInfo& info = find_field(name);
  if (!src.flat) throw InvalidInput(error_message("field " + name, "no flattening given"));
  const Flattening& f = *src.flat;
  const TriMesh m = unmirrored_mesh(f);  // a piece mirrored by its placement is no flip
  if (info.location == FieldLocation::vertex) return vertex_field(name, src);
  if (name == "piece") {
    if (f.piece.size() != m.num_faces()) return Eigen::VectorXd::Zero(m.num_faces());
    return f.piece.cast<double>();
  }
  if (name == "cr") {
    if (f.curve_error.size() != m.num_faces())
      throw InvalidInput(error_message("field cr", "needs a piecewise grid method (revolution, geodesic, relax)"));
    return f.curve_error;
  }
  // Distortion fields, measured like the report: physical millimetres, or after the one global
  // scale that makes flat area equal surface area for methods whose flat scale is arbitrary.
  const double scale = f.uv_scale_is_physical ? 1.0 : area_normalising_scale(m);
  const AffineDistortion d = affine_distortion(m, scale);
  if (name == "conformal") return per_triangle(d, [](double p, double q, Eigen::Index) { return p / q; });
  if (name == "area") return per_triangle(d, [](double p, double q, Eigen::Index) { return std::log2(p * q); });
  if (name == "isometric") return per_triangle(d, [](double p, double q, Eigen::Index) { return std::max(p, 1 / q); });
  if (name == "dp") return per_triangle(d, [](double p, double, Eigen::Index) { return p; });
  if (name == "dq") return per_triangle(d, [](double, double q, Eigen::Index) { return q; });
  if (name == "symmetric_dirichlet")
    return per_triangle(d, [](double p, double q, Eigen::Index) { return p * p + q * q + 1 / (p * p) + 1 / (q * q); });
  if (name == "flipped")
    return per_triangle(d, [&](double, double, Eigen::Index t) { return d.flag[t] == 1 ? 1.0 : 0.0; });
  // edge_error
  return per_triangle(d, [&](double, double, Eigen::Index t) {
    double e = 0;
    for (int k = 0; k < 3; ++k) {
      const int k2 = (k + 1) % 3;
      const double L3 = (m.V.row(m.F(t, k2)) - m.V.row(m.F(t, k))).norm();
      const double L2 = scale * (m.UV.row(m.FUV(t, k2)) - m.UV.row(m.FUV(t, k))).norm();
      if (L3 > 0) e = std::max(e, std::abs(L2 - L3) / L3);
    }
    return e;
  });
}

}  // namespace unfurl
