#include "core/flatten/charts/auto_pieces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <tuple>
#include <utility>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/disc_growth.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/layout_charts.h"
#include "core/mesh/validate.h"

namespace unfurl {

MatrixX2d exact_triangle_uv(const TriMesh& mesh) {
  MatrixX2d uv = MatrixX2d::Zero(mesh.num_vertices(), 2);
  if (mesh.num_faces() == 0) return uv;
  const Eigen::Vector3d a = mesh.V.row(mesh.F(0, 0)), b = mesh.V.row(mesh.F(0, 1)), c = mesh.V.row(mesh.F(0, 2));
  const Eigen::Vector3d n = (b - a).cross(c - a);
  Eigen::Vector2d pb(0, 0), pc(0, 0);
  if (n.norm() > 0) {
    const Eigen::Vector3d e1 = (b - a).normalized(), e2 = n.normalized().cross(e1);
    pb = {(b - a).norm(), 0};
    pc = {(c - a).dot(e1), (c - a).dot(e2)};
  } else {  // collinear corners: on the line through them, lengths kept
    const Eigen::Vector3d d = (b - a).norm() > 0   ? (b - a).normalized()
                              : (c - a).norm() > 0 ? (c - a).normalized()
                                                   : Eigen::Vector3d::UnitX().eval();
    pb = {(b - a).dot(d), 0};
    pc = {(c - a).dot(d), 0};
  }
  uv.row(mesh.F(0, 1)) = pb.transpose();
  uv.row(mesh.F(0, 2)) = pc.transpose();
  uv.row(mesh.F(0, 0)) << 0, 0;
  return uv;
}

namespace {

struct LocalPiece {
  TriMesh mesh;
  std::vector<int> source_vertex;
};

// The faces as a mesh of their own (vertices in order of first use). `local` is #V, all -1, and is
// left so.
LocalPiece local_piece(const TriMesh& m, const std::vector<int>& faces, std::vector<int>& local) {
  LocalPiece p;
  p.mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int v = m.F(faces[i], k);
      int& l = local[static_cast<size_t>(v)];
      if (l < 0) {
        l = static_cast<int>(p.source_vertex.size());
        p.source_vertex.push_back(v);
      }
      p.mesh.F(static_cast<Eigen::Index>(i), k) = l;
    }
  p.mesh.V.resize(static_cast<Eigen::Index>(p.source_vertex.size()), 3);
  for (size_t l = 0; l < p.source_vertex.size(); ++l) {
    p.mesh.V.row(static_cast<Eigen::Index>(l)) = m.V.row(p.source_vertex[l]);
    local[static_cast<size_t>(p.source_vertex[l])] = -1;
  }
  return p;
}

// A connected, manifold, consistently oriented mesh with one boundary loop and Euler characteristic 1.
bool is_disc(const TriMesh& m) {
  for (int f = 0; f < m.num_faces(); ++f)
    if (m.F(f, 0) == m.F(f, 1) || m.F(f, 1) == m.F(f, 2) || m.F(f, 0) == m.F(f, 2)) return m.num_faces() == 1;
  const ValidationReport r = validate(m);
  return r.ok() && r.non_manifold_edges.empty() && r.non_manifold_vertices.empty() && r.orientation_conflicts.empty() &&
         r.num_components == 1 && r.boundary_loop_lengths.count == 1 && r.euler_characteristic == 1;
}

struct Evaluation {
  bool ok = false;
  PieceUv uv;
  double isometric = NAN;  // area-weighted mean
};

class Evaluator {
 public:
  Evaluator(const PieceFlattener& f, const AutoPiecesOptions& o) : flatten_(f), opts_(o) {}

  Evaluation operator()(const TriMesh& local) {
    Evaluation e;
    if (local.num_faces() == 1) {
      e.uv.uv = exact_triangle_uv(local);
      e.ok = true;  // an isometry: never flipped, never over any threshold
      e.isometric = 1;
      return e;
    }
    ++calls;
    try {
      e.uv = flatten_(local);
    } catch (const InvalidInput&) {
      return e;
    } catch (const SolverError&) {
      return e;
    }
    if (e.uv.uv.rows() != local.num_vertices() || !e.uv.uv.allFinite()) return e;
    TriMesh m = local;
    m.UV = e.uv.uv;
    m.FUV = m.F;
    const Flattening one = single_chart_flattening("piece", m, true);
    for (const Problem& p : check_flattening(one))
      if (p.kind == Problem::Kind::Flipped || p.kind == Problem::Kind::Degenerate ||
          p.kind == Problem::Kind::SelfOverlap || p.kind == Problem::Kind::NonFinite || p.kind == Problem::Kind::Empty)
        return e;
    const DistortionSummary s = summarize_distortion(m);
    e.isometric = s.isometric.mean;
    e.ok = !(e.isometric > opts_.max_distortion);  // NaN (nothing measurable: zero-area triangles) passes
    return e;
  }

  int calls = 0;

 private:
  const PieceFlattener& flatten_;
  const AutoPiecesOptions& opts_;
};

struct Piece {
  std::vector<int> faces;
  PieceUv uv;
  double isometric = NAN;
  bool alive = true;
  int version = 0;
};

double edge_length(const TriMesh& m, int f, int k) {
  return (m.V.row(m.F(f, (k + 1) % 3)) - m.V.row(m.F(f, k))).norm();
}

}  // namespace

AutoPiecesResult auto_pieces(const TriMesh& mesh, const std::string& method, const PieceFlattener& flatten_piece,
                             const AutoPiecesOptions& opts, std::uint64_t options_id) {
  const std::string& where = method;
  if (!(opts.max_distortion >= 1))
    throw InvalidInput(error_message(where, "max_distortion must be at least 1 (1: isometric)"));
  if (!(opts.max_normal_angle > 0 && opts.max_normal_angle <= M_PI))
    throw InvalidInput(error_message(where, "max_normal_angle must be in (0, pi]"));
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  if (nv == 0 || nf == 0)
    throw InvalidInput(
        error_message(where, "empty mesh (" + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)"));
  require_valid_face_indices(mesh, where);
  for (int v = 0; v < nv; ++v)
    if (!mesh.V.row(v).allFinite())
      throw InvalidInput(error_message(where, "vertex " + std::to_string(v) + " is not finite"));

  AutoPiecesResult out;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  const ChartAdjacency adj = chart_adjacency(mesh);
  DiscGrowScratch scratch;
  std::vector<int> local(static_cast<size_t>(nv), -1);
  Evaluator evaluate(flatten_piece, opts);
  std::vector<Piece> pieces;
  std::vector<std::vector<int>> work;

  // 1-2. Parts in breadth-first order; discs tried whole, the rest (and failed discs) grown.
  constexpr int kFree = -1;
  std::vector<int> label(static_cast<size_t>(nf), kFree);
  std::vector<char> seen(static_cast<size_t>(nf), 0);
  int next_region = 0;
  DiscGrowOptions grow;
  grow.cost = DiscGrowOptions::Cost::Flatness;
  grow.max_normal_angle = opts.max_normal_angle;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (seen[static_cast<size_t>(f0)]) continue;
    std::vector<int> order = {f0};
    seen[static_cast<size_t>(f0)] = 1;
    for (size_t i = 0; i < order.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const int g = adj.neighbour(order[i], k);
        if (g >= 0 && !seen[static_cast<size_t>(g)]) {
          seen[static_cast<size_t>(g)] = 1;
          order.push_back(g);
        }
      }
    ++out.parts;
    const LocalPiece whole = local_piece(mesh, order, local);
    if (is_disc(whole.mesh)) {
      Evaluation e = evaluate(whole.mesh);
      if (e.ok) {
        ++out.whole_discs;
        for (int f : order) label[static_cast<size_t>(f)] = next_region;
        ++next_region;
        pieces.push_back({order, std::move(e.uv), e.isometric});
        continue;
      }
    }
    std::vector<std::vector<int>> grown =
        cover_by_discs(adj, mesh, order, {}, label, kFree, next_region, {}, grow, scratch);
    next_region += static_cast<int>(grown.size());
    out.grown += static_cast<int>(grown.size());
    for (auto& g : grown) work.push_back(std::move(g));
  }

  const double ms_grow = ms_since(t0);
  const int calls_grow = evaluate.calls;
  const auto t1 = Clock::now();
  // 3. Check and split.
  int split_free = -2;
  while (!work.empty()) {
    std::vector<int> faces = std::move(work.back());
    work.pop_back();
    const LocalPiece lp = local_piece(mesh, faces, local);
    Evaluation e = evaluate(lp.mesh);
    if (e.ok || faces.size() == 1) {
      pieces.push_back({std::move(faces), std::move(e.uv), e.isometric});
      continue;
    }
    ++out.splits;
    const int free_label = split_free--;
    double total = 0;
    for (int f : faces) {
      label[static_cast<size_t>(f)] = free_label;
      total += adj.area[static_cast<size_t>(f)];
    }
    auto farthest = [&](int from) {
      const Eigen::Vector3d c = adj.centroid.row(from);
      int best = faces.front() == from ? faces.back() : faces.front();
      double d = -1;
      for (int f : faces) {
        const double x = (adj.centroid.row(f) - c.transpose()).squaredNorm();
        if (f != from && x > d) {
          d = x;
          best = f;
        }
      }
      return best;
    };
    const int s1 = farthest(faces.front()), s2 = farthest(s1);
    DiscGrowOptions half;
    half.cost = DiscGrowOptions::Cost::Distance;
    half.max_faces = static_cast<int>(faces.size()) - 1;
    DiscGrowOptions first = half;
    first.max_area = total / 2;
    std::vector<std::vector<int>> children =
        cover_by_discs(adj, mesh, faces, {s1, s2}, label, free_label, next_region, {first, half}, half, scratch);
    next_region += static_cast<int>(children.size());
    for (auto& c : children) work.push_back(std::move(c));
  }

  const double ms_split = ms_since(t1);
  const int calls_split = evaluate.calls;
  const auto t2 = Clock::now();
  // 4. Merge neighbours, longest shared seam first, while the union passes.
  for (size_t p = 0; p < pieces.size(); ++p)
    for (int f : pieces[p].faces) label[static_cast<size_t>(f)] = static_cast<int>(p);
  std::vector<double> perimeter(pieces.size(), 0.0);
  auto shared = [&](int p) {  // the crossable seam to each neighbour; sets the piece's perimeter
    std::map<int, double> s;
    double per = 0;
    for (int f : pieces[static_cast<size_t>(p)].faces)
      for (int k = 0; k < 3; ++k) {
        const int g = adj.neighbour(f, k);
        if (g >= 0 && label[static_cast<size_t>(g)] == p) continue;
        const double l = edge_length(mesh, f, k);
        per += l;
        if (g >= 0) s[label[static_cast<size_t>(g)]] += l;
      }
    perimeter[static_cast<size_t>(p)] = per;
    return s;
  };
  // Two discs make a disc when what they share is one path of edges, each crossable between them:
  // then #shared vertices - #shared edges = 1 (a path; a closed loop gives 0, a path and a touching
  // vertex 2), and the union's Euler characteristic is 1 + 1 - 1.
  std::vector<int> vmark(static_cast<size_t>(nv), 0), emark(static_cast<size_t>(adj.topo.num_edges()), 0);
  int stamp = 0;
  auto union_is_disc = [&](const std::vector<int>& a, const std::vector<int>& b) {
    if (!adj.joinable[static_cast<size_t>(a.front())] || !adj.joinable[static_cast<size_t>(b.front())])
      return false;  // a triangle that repeats a vertex stays alone
    ++stamp;
    for (int f : a)
      for (int k = 0; k < 3; ++k) {
        vmark[static_cast<size_t>(mesh.F(f, k))] = stamp;
        emark[static_cast<size_t>(adj.topo.FE(f, k))] = stamp;
      }
    const int ia = label[static_cast<size_t>(a.front())];
    long long sv = 0, se = 0, crossing = 0;
    for (int f : b)
      for (int k = 0; k < 3; ++k) {
        int& v = vmark[static_cast<size_t>(mesh.F(f, k))];
        if (v == stamp) {
          ++sv;
          v = -stamp;  // count once
        }
        int& e = emark[static_cast<size_t>(adj.topo.FE(f, k))];
        if (e == stamp) {
          ++se;
          e = -stamp;
        } else if (e == -stamp) {
          return false;  // two sides of b on an edge of a
        }
        const int g = adj.neighbour(f, k);
        if (g >= 0 && label[static_cast<size_t>(g)] == ia) ++crossing;
      }
    return sv - se == 1 && crossing == se;
  };
  if (opts.merge) {
    // Cheapest first: the union's size over the share of the smaller outline that would close, so
    // small pieces join first and sizes grow evenly (the work stays near #F log #pieces), and the
    // total flattened in merges is capped at merge_budget times the mesh.
    using Candidate = std::tuple<double, int, int, int, int>;  // key, a, b, version a, version b
    std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
    std::vector<std::map<int, double>> around(pieces.size());
    for (int p = 0; p < static_cast<int>(pieces.size()); ++p) around[static_cast<size_t>(p)] = shared(p);
    auto key = [&](int a, int b, double len) {
      const double faces = static_cast<double>(pieces[static_cast<size_t>(a)].faces.size() +
                                               pieces[static_cast<size_t>(b)].faces.size());
      return faces * std::min(perimeter[static_cast<size_t>(a)], perimeter[static_cast<size_t>(b)]) /
             std::max(len, 1e-300);
    };
    for (int p = 0; p < static_cast<int>(pieces.size()); ++p)
      for (const auto& [q, len] : around[static_cast<size_t>(p)])
        if (q > p) queue.emplace(key(p, q, len), p, q, 0, 0);
    double work = 0;
    const double budget = opts.merge_budget * static_cast<double>(nf);
    while (!queue.empty() && work < budget) {
      const auto [k, a, b, va, vb] = queue.top();
      queue.pop();
      Piece &A = pieces[static_cast<size_t>(a)], &B = pieces[static_cast<size_t>(b)];
      if (!A.alive || !B.alive || A.version != va || B.version != vb) continue;
      if (!union_is_disc(A.faces, B.faces)) continue;
      std::vector<int> faces = A.faces;
      faces.insert(faces.end(), B.faces.begin(), B.faces.end());
      const LocalPiece lp = local_piece(mesh, faces, local);
      work += static_cast<double>(faces.size());
      Evaluation e = evaluate(lp.mesh);
      if (!e.ok) continue;
      ++out.merges;
      A.faces = std::move(faces);
      A.uv = std::move(e.uv);
      A.isometric = e.isometric;
      ++A.version;
      B.alive = false;
      B.faces.clear();
      for (int f : A.faces) label[static_cast<size_t>(f)] = a;
      const std::map<int, double> s = shared(a);
      for (const auto& [q, l] : s) {
        shared(q);  // its perimeter is unchanged, but keep it exact
        const int x = std::min(a, q), y = std::max(a, q);
        queue.emplace(key(a, q, l), x, y, pieces[static_cast<size_t>(x)].version,
                      pieces[static_cast<size_t>(y)].version);
      }
    }
  }

  const double ms_merge = ms_since(t2);
  // Charts, in order of their least face.
  std::vector<std::pair<int, Piece*>> alive;
  for (Piece& p : pieces)
    if (p.alive) alive.emplace_back(*std::min_element(p.faces.begin(), p.faces.end()), &p);
  std::sort(alive.begin(), alive.end());
  const std::uint64_t mesh_id = IdentityHash().add(std::string("mesh")).add_matrix(mesh.V).add_matrix(mesh.F).value();
  std::vector<Chart> charts;
  charts.reserve(alive.size());
  for (auto& [least, p] : alive) {
    Chart c;
    LocalPiece lp = local_piece(mesh, p->faces, local);  // the vertex order the piece was flattened in
    c.mesh = std::move(lp.mesh);
    c.mesh.UV = std::move(p->uv.uv);
    c.mesh.FUV = c.mesh.F;
    c.source_vertex = std::move(lp.source_vertex);
    c.figures.method = method;
    c.figures.max_distortion = opts.max_distortion;
    c.figures.iterations = p->uv.iterations;
    c.figures.converged = p->uv.converged;
    std::vector<int> sorted = p->faces;
    std::sort(sorted.begin(), sorted.end());
    c.faces_id = IdentityHash().add(mesh_id).add(sorted).value();
    c.id = IdentityHash().add(c.faces_id).add(method).add(options_id).value();
    charts.push_back(std::move(c));
  }
  layout_charts(charts);
  out.flattenings = evaluate.calls;
  char line[256];
  std::snprintf(line, sizeof line,
                "automatic pieces: %zu pieces from %d part(s) (%d kept whole), %d grown in normal cones of %.0f deg, "
                "%d split, %d merged; each piece flip-free, not overlapping itself, mean isometric distortion <= %g",
                charts.size(), out.parts, out.whole_discs, out.grown, opts.max_normal_angle * 180 / M_PI, out.splits,
                out.merges, opts.max_distortion);
  char timing[200];
  std::snprintf(timing, sizeof timing,
                "automatic pieces: %d flattenings: parts and growth %.0f ms (%d), check and split %.0f ms (%d), merge "
                "%.0f ms (%d)",
                evaluate.calls, ms_grow, calls_grow, ms_split, calls_split - calls_grow, ms_merge,
                evaluate.calls - calls_split);
  out.flattening = assemble_flattening(method, mesh.V, std::move(charts), true, {line, timing});
  return out;
}

Flattening flatten_auto_pieces(const TriMesh& mesh, const std::string& method, const PieceFlattener& flatten_piece,
                               const AutoPiecesOptions& opts, std::uint64_t options_id) {
  return auto_pieces(mesh, method, flatten_piece, opts, options_id).flattening;
}

}  // namespace unfurl
