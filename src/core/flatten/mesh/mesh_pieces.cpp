#include "core/flatten/mesh/mesh_pieces.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/auto_pieces.h"
#include "core/flatten/charts/curve_flat_direction.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/layout_charts.h"
#include "core/flatten/charts/piece_outcome.h"
#include "core/flatten/mesh/mesh_curve.h"
#include "core/flatten/mesh/vertex_uv_flattening.h"

namespace unfurl {

namespace {

// Face f alone as a piece, laid out exactly (exact_triangle_uv: a collinear or repeated corner on a
// line, lengths kept): the rule for a degenerate face that no growth takes, as automatic pieces use.
MeshPiece lone_face_piece(const TriMesh& mesh, int f) {
  TriMesh one;
  one.V.resize(3, 3);
  one.F.resize(1, 3);
  for (int k = 0; k < 3; ++k) {
    one.V.row(k) = mesh.V.row(mesh.F(f, k));
    one.F(0, k) = k;
  }
  const MatrixX2d uv = exact_triangle_uv(one);
  MeshPiece p;
  p.faces = {f};
  p.ring = {1};  // the one ring right of its own corners: curve_metric holds the curve and that ring
  p.right_rings = 1;
  p.curve_metric = {0.0, 0.0};
  for (int k = 0; k < 3; ++k)
    if (std::find(p.vertices.begin(), p.vertices.end(), mesh.F(f, k)) == p.vertices.end())
      p.vertices.push_back(mesh.F(f, k));
  p.curve = p.vertices;  // its distinct corners in face order
  if (p.curve.size() < 2) p.curve.push_back(p.curve.front());
  std::sort(p.vertices.begin(), p.vertices.end());
  p.P.resize(static_cast<Eigen::Index>(p.vertices.size()), 2);
  for (int k = 2; k >= 0; --k) {  // corner 0 last: a repeated corner takes its first place
    const auto at = std::lower_bound(p.vertices.begin(), p.vertices.end(), mesh.F(f, k)) - p.vertices.begin();
    p.P.row(at) = uv.row(k);
  }
  return p;
}

}  // namespace

std::vector<int> automatic_mesh_curve(const MeshGraph& g, const std::vector<unsigned char>& free_face) {
  const auto it = std::find(free_face.begin(), free_face.end(), 1);
  if (it == free_face.end()) return {};
  FreeRegionSweep sweep(g);
  return automatic_mesh_curve(g, free_face, static_cast<int>(it - free_face.begin()), sweep);
}

std::vector<int> automatic_mesh_curve(const MeshGraph& g, const std::vector<unsigned char>& free_face, int f0,
                                      FreeRegionSweep& sweep) {
  const int a = sweep.sweep(g.mesh->F(f0, 0), free_face);
  const int b = sweep.sweep(a, free_face);
  std::vector<int> path;
  for (int v = b; v != -1; v = sweep.parent(v)) path.push_back(v);
  std::reverse(path.begin(), path.end());
  if (path.size() < 2) return {g.mesh->F(f0, 0), g.mesh->F(f0, 1)};
  return path;
}

std::vector<MeshPiece> flatten_mesh_pieces(const MeshGraph& g, const MeshDevelopFn& develop,
                                           const PiecesOptions& opts) {
  if (!opts.curves.empty())
    throw InvalidInput(error_message("curve " + describe_curve(opts.curves.front()),
                                     "isoparametric curves need a parametric surface; on a mesh give v:I,J,... or "
                                     "p:x,y,z/x,y,z"));
  if (!opts.curve_grow.empty() && opts.curve_grow.size() != opts.mesh_curves.size())
    throw InvalidInput(error_message("pieces", "curve_grow must have one entry per curve"));
  const int nf = g.mesh->num_faces();
  std::vector<unsigned char> free_face(static_cast<size_t>(nf), 1);
  int free_count = nf;
  std::vector<MeshPiece> pieces;
  auto add = [&](MeshPiece p, bool automatic, double ms) {
    for (int f : p.faces) {
      free_face[static_cast<size_t>(f)] = 0;
      --free_count;
    }
    p.automatic = automatic;
    p.ms = ms;
    pieces.push_back(std::move(p));
    if (opts.progress) opts.progress->fraction = 1.0 - static_cast<double>(free_count) / std::max(nf, 1);
  };
  auto timed = [&](const std::vector<int>& path, const GrowOptions& grow, double& ms) {
    const auto t0 = std::chrono::steady_clock::now();
    MeshPiece p = develop(g, path, free_face, grow);
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return p;
  };
  for (size_t k = 0; k < opts.mesh_curves.size(); ++k) {
    check_cancel(opts.progress, "pieces");
    const std::vector<int> path = resolve_mesh_curve(g, opts.mesh_curves[k]);
    double ms = 0;
    MeshPiece p = timed(path, opts.curve_grow.empty() ? opts.grow : opts.curve_grow[k], ms);
    if (p.faces.empty())
      throw InvalidInput(error_message("curve " + describe_mesh_curve(opts.mesh_curves[k]),
                                       "touches no face that is still free (already flattened)"));
    add(std::move(p), false, ms);
  }
  // Faces only leave the free set, so the first free face is found by a cursor that only moves on,
  // and the sweeps reuse their buffers: each piece costs what its free region holds, not #F + #V.
  FreeRegionSweep sweep(g);
  int first_free = 0;
  while (opts.auto_cover && free_count > 0) {
    check_cancel(opts.progress, "pieces");
    while (first_free < nf && !free_face[static_cast<size_t>(first_free)]) ++first_free;
    if (first_free == nf) break;  // every face taken (free_count counts a face once per piece)
    std::vector<int> path = automatic_mesh_curve(g, free_face, first_free, sweep);
    const auto t0 = std::chrono::steady_clock::now();
    double ms = 0;
    // A piece is taken only under its thresholds. The free region's diameter comes first; where it grows
    // nothing, or only a ring above the threshold (a short path whose developed corners close the fans
    // around it badly: a lone triangle or a fan of three, left between pieces), its first edge alone
    // (whose rings unfold exactly); then a side of the region's first free face; and a face that none of
    // these grows (a degenerate one: a repeated corner or zero area) becomes a piece of its own.
    auto grow = [&](const std::vector<int>& c) {
      MeshPiece q;  // a curve of one repeated vertex (a degenerate face's) grows nothing
      if (c.size() >= 2 && c[0] != c[1]) q = timed(c, opts.grow, ms);
      return q;
    };
    auto taken = [](const MeshPiece& q) { return !q.faces.empty() && !q.over_threshold; };
    MeshPiece p = grow(path);
    if (!taken(p) && path.size() > 2) p = grow({path[0], path[1]});
    if (!taken(p)) {
      const int f0 = first_free, a = g.mesh->F(f0, 0), b = g.mesh->F(f0, 1);
      if (a != b && b != g.mesh->F(f0, 2) && a != g.mesh->F(f0, 2)) {
        try {
          p = grow({a, b});
        } catch (const InvalidInput&) {  // a zero-area face's side: no development through it
          p = MeshPiece{};
        }
      }
      if (!taken(p)) p = lone_face_piece(*g.mesh, f0);
    }
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    add(std::move(p), true, ms);
  }
  if (opts.progress) opts.progress->fraction = 1.0;
  return pieces;
}

Flattening mesh_pieces_flattening(const TriMesh& mesh, const std::vector<MeshPiece>& pieces, const std::string& method,
                                  std::uint64_t options_id) {
  const std::uint64_t mesh_id = mesh_identity(mesh);
  std::vector<Chart> charts;
  charts.reserve(pieces.size());
  std::unordered_map<int, int> local;
  for (const MeshPiece& p : pieces) {
    Chart c;
    local.clear();
    const Eigen::Index n = static_cast<Eigen::Index>(p.vertices.size());
    c.mesh.V.resize(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      local[p.vertices[static_cast<size_t>(i)]] = static_cast<int>(i);
      c.mesh.V.row(i) = mesh.V.row(p.vertices[static_cast<size_t>(i)]);
    }
    c.source_vertex = p.vertices;
    c.mesh.UV = p.P;
    c.mesh.F.resize(static_cast<Eigen::Index>(p.faces.size()), 3);
    c.curve_error.resize(static_cast<Eigen::Index>(p.faces.size()));
    for (size_t k = 0; k < p.faces.size(); ++k) {
      for (int j = 0; j < 3; ++j) c.mesh.F(static_cast<Eigen::Index>(k), j) = local.at(mesh.F(p.faces[k], j));
      c.curve_error[static_cast<Eigen::Index>(k)] = p.face_metric(k);
    }
    c.mesh.FUV = c.mesh.F;
    ChartFigures& fig = c.figures;
    fig.method = method;
    fig.initial_curve = VertexPath{p.curve};
    {  // the grain: the least-squares direction of the curve's flat points (curve_flat_direction.h)
      MatrixX2d C(static_cast<Eigen::Index>(p.curve.size()), 2);
      Eigen::Index n = 0;
      for (int v : p.curve)
        if (const auto it = local.find(v); it != local.end()) C.row(n++) = c.mesh.UV.row(it->second);
      fig.curve_direction = curve_flat_direction(C.topRows(n));
    }
    copy_piece_outcome(p, fig);
    std::vector<int> sorted = p.faces;
    std::sort(sorted.begin(), sorted.end());
    c.faces_id = IdentityHash().add(mesh_id).add(sorted).value();
    c.id = IdentityHash().add(c.faces_id).add(method).add(options_id).add(p.curve).value();
    charts.push_back(std::move(c));
  }
  layout_charts(charts);
  return assemble_flattening(method, mesh.V, std::move(charts), true);
}

}  // namespace unfurl
