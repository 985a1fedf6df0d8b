#include "core/flatten/mesh/lscm_solver.h"

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#ifdef UNFURL_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#include <Eigen/SparseCholesky>

#include "core/error.h"
#include "core/flatten/energy/factor_threads.h"
#include "core/flatten/mesh/triangle_frame.h"
#include "core/mesh/disjoint_sets.h"

namespace unfurl {

using Complex = std::complex<double>;
using SparseC = Eigen::SparseMatrix<Complex>;

struct LscmSolver::Factor {
#ifdef UNFURL_HAVE_CHOLMOD
  // CHOLMOD's supernodal factor from kSupernodalFrom unknowns; below, Eigen's SimplicialLDLT, whose
  // fixed cost is lower (no BLAS call per supernode, no OpenMP team). Measured on open hemisphere
  // grids, one shared core: simplicial 0.7-1.1 ms against 1.9-2.1 ms at 684 triangles, 24-25 against
  // 28-34 ms at 9940, even at 19404 (71-87 against 61-83 ms), 1.0-1.4 s against 0.45-0.57 s at
  // 99904. Automatic pieces (charts/auto_pieces.h) flatten hundreds of small pieces: on the 89k-face
  // refined_elephant.off the LSCM solves took 1.0-1.35 s instead of 2.0 s.
  static constexpr int kSupernodalFrom = 10000;
  Eigen::CholmodSupernodalLLT<SparseC, Eigen::Lower> llt;
  bool supernodal = false;
#endif
  Eigen::SimplicialLDLT<SparseC, Eigen::Lower> ldlt;
  template <class Rhs>
  Eigen::VectorXcd solve(const Rhs& b, bool& ok) const {
#ifdef UNFURL_HAVE_CHOLMOD
    if (supernodal) {
      Eigen::VectorXcd x = llt.solve(b);
      ok = llt.info() == Eigen::Success;
      return x;
    }
#endif
    Eigen::VectorXcd x = ldlt.solve(b);
    ok = ldlt.info() == Eigen::Success;
    return x;
  }
  bool compute(const SparseC& H) {
#ifdef UNFURL_HAVE_CHOLMOD
    supernodal = H.rows() >= kSupernodalFrom;
    if (supernodal) {
      llt.cholmod().print = 0;  // failures are reported by the caller's SolverError
      limit_factor_threads();
      llt.compute(H);
      return llt.info() == Eigen::Success;
    }
#endif
    ldlt.compute(H);
    return ldlt.info() == Eigen::Success;
  }
};

void check_lscm_input(const TriMesh& m) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  if (nv == 0 || nf == 0) {
    throw InvalidInput(
        error_message("lscm", "empty mesh (" + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)"));
  }
  for (int v = 0; v < nv; ++v) {
    if (!m.V.row(v).allFinite())
      throw InvalidInput(error_message("lscm", "vertex " + std::to_string(v) + " is not finite"));
  }
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      if (m.F(f, k) < 0 || m.F(f, k) >= nv) {
        throw InvalidInput(error_message("lscm", "face " + std::to_string(f) + " has vertex " +
                                                     std::to_string(m.F(f, k)) + " outside 0.." +
                                                     std::to_string(nv - 1)));
      }
    }
  }
}

namespace {

// Calls emit(a, b, H_ab) for every corner pair (a, b) of every kept triangle, a and b mesh vertices:
// H_ab = conj(w_a) w_b = (e_a . e_b + i e_a x e_b) / (2 A) with e_k the side opposite corner k. On a
// counter-clockwise frame e_k x e_(k+1) = 2 A exactly, so the imaginary part is +1 from corner k to
// k+1, -1 back and 0 on the diagonal: kept exact, so that it cancels exactly on interior edges.
template <class Emit>
void for_each_form_entry(const TriMesh& m, const std::vector<double>& area, const std::vector<bool>& keep,
                         Emit&& emit) {
  for (int f = 0; f < m.num_faces(); ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    const std::array<Eigen::Vector2d, 3> x = triangle_local_frame(m, f);
    const std::array<Eigen::Vector2d, 3> e = {x[2] - x[1], x[0] - x[2], x[1] - x[0]};
    const double inv = 1.0 / (2 * area[static_cast<size_t>(f)]);
    for (int j = 0; j < 3; ++j) {
      const int a = m.F(f, j);
      emit(a, a, Complex(e[static_cast<size_t>(j)].squaredNorm() * inv, 0.0));
      const int k = (j + 1) % 3, b = m.F(f, k);
      const double re = e[static_cast<size_t>(j)].dot(e[static_cast<size_t>(k)]) * inv;
      emit(a, b, Complex(re, 1.0));
      emit(b, a, Complex(re, -1.0));
    }
  }
}

}  // namespace

SparseC lscm_energy_form(const TriMesh& mesh) {
  check_lscm_input(mesh);
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  std::vector<Eigen::Triplet<Complex>> trip;
  trip.reserve(static_cast<size_t>(mesh.num_faces()) * 9);
  for_each_form_entry(mesh, area, keep, [&](int a, int b, Complex h) { trip.emplace_back(a, b, h); });
  SparseC H(mesh.num_vertices(), mesh.num_vertices());
  H.setFromTriplets(trip.begin(), trip.end());
  return H;
}

LscmSolver::LscmSolver() = default;

LscmSolver::LscmSolver(const TriMesh& mesh) { build(mesh, nullptr, true); }

LscmSolver::LscmSolver(const TriMesh& mesh, std::vector<int> pinned) { build(mesh, &pinned, true); }

LscmSolver LscmSolver::unfactored(const TriMesh& mesh) {
  LscmSolver s;
  s.build(mesh, nullptr, false);
  return s;
}

LscmSolver::~LscmSolver() = default;
LscmSolver::LscmSolver(LscmSolver&&) noexcept = default;
LscmSolver& LscmSolver::operator=(LscmSolver&&) noexcept = default;

void LscmSolver::build(const TriMesh& mesh, const std::vector<int>* pinned, bool factor) {
  check_lscm_input(mesh);
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  num_vertices_ = nv;
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  dropped_ = 0;
  for (bool k : keep) dropped_ += !k;

  // Components over the triangles of positive area.
  DisjointSets sets(nv);
  std::vector<bool> used(static_cast<size_t>(nv), false);
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(mesh.F(f, k))] = true;
    sets.unite(mesh.F(f, 0), mesh.F(f, 1));
    sets.unite(mesh.F(f, 0), mesh.F(f, 2));
  }
  std::vector<int> comp_of_root(static_cast<size_t>(nv), -1), comp(static_cast<size_t>(nv), -1);
  int nc = 0;
  for (int v = 0; v < nv; ++v) {
    if (!used[static_cast<size_t>(v)]) continue;
    int& c = comp_of_root[static_cast<size_t>(sets.find(v))];
    if (c < 0) c = nc++;
    comp[static_cast<size_t>(v)] = c;
  }
  Eigen::VectorXi piece(nf);
  for (int f = 0; f < nf; ++f) {
    int c = -1;
    for (int k = 0; k < 3 && c < 0; ++k) c = comp[static_cast<size_t>(mesh.F(f, k))];
    if (c < 0) {
      throw InvalidInput(error_message(
          "lscm", "face " + std::to_string(f) + " belongs to no triangle of positive area (a degenerate component)"));
    }
    piece[f] = c;
  }

  // Boundary edges (used by one kept triangle) give each component its boundary vertices. The
  // undirected edges (a < b) are bucketed by a (a counting sort, linear in #F) and sorted by b
  // within each bucket: the order of sorting the pairs, without sorting 3 #F of them.
  std::vector<int> edge_start(static_cast<size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    for (int k = 0; k < 3; ++k) ++edge_start[static_cast<size_t>(std::min(mesh.F(f, k), mesh.F(f, (k + 1) % 3))) + 1];
  }
  for (int v = 0; v < nv; ++v) edge_start[static_cast<size_t>(v) + 1] += edge_start[static_cast<size_t>(v)];
  std::vector<int> edge_end(static_cast<size_t>(edge_start.back()));
  {
    std::vector<int> fill(edge_start.begin(), edge_start.end() - 1);
    for (int f = 0; f < nf; ++f) {
      if (!keep[static_cast<size_t>(f)]) continue;
      for (int k = 0; k < 3; ++k) {
        const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
        edge_end[static_cast<size_t>(fill[static_cast<size_t>(std::min(a, b))]++)] = std::max(a, b);
      }
    }
  }
  std::vector<std::vector<int>> boundary(static_cast<size_t>(nc));
  // Euler characteristic V - E + F of each component: 1 for a topological disc.
  std::vector<long long> euler(static_cast<size_t>(nc), 0);
  for (int v = 0; v < nv; ++v)
    if (comp[static_cast<size_t>(v)] >= 0) ++euler[static_cast<size_t>(comp[static_cast<size_t>(v)])];
  for (int f = 0; f < nf; ++f)
    if (keep[static_cast<size_t>(f)]) ++euler[static_cast<size_t>(piece[f])];
  for (int a = 0; a < nv; ++a) {
    const auto first = edge_end.begin() + edge_start[static_cast<size_t>(a)];
    const auto last = edge_end.begin() + edge_start[static_cast<size_t>(a) + 1];
    if (first == last) continue;
    std::sort(first, last);
    const size_t c = static_cast<size_t>(comp[static_cast<size_t>(a)]);
    for (auto i = first; i != last;) {
      auto j = i;
      while (j != last && *j == *i) ++j;
      --euler[c];
      if (j - i == 1) {
        boundary[c].push_back(a);
        boundary[c].push_back(*i);
      }
      i = j;
    }
  }
  // Pins: the two farthest-apart boundary vertices, by a double sweep.
  farthest_.assign(static_cast<size_t>(nc), {});
  pin_distance_.assign(static_cast<size_t>(nc), 0.0);
  auto farthest = [&](const std::vector<int>& cand, int from) {
    int best = from;
    double d = -1;
    for (int v : cand) {
      const double e = (mesh.V.row(v) - mesh.V.row(from)).squaredNorm();
      if (e > d) {
        d = e;
        best = v;
      }
    }
    return best;
  };
  for (int c = 0; c < nc; ++c) {
    const std::vector<int>& b = boundary[static_cast<size_t>(c)];
    if (b.empty()) {
      throw InvalidInput(error_message("lscm", "piece " + std::to_string(c) +
                                                   " is closed (no boundary edge): a closed surface cannot be "
                                                   "flattened in one piece, cut it first"));
    }
    if (euler[static_cast<size_t>(c)] != 1) {
      throw InvalidInput(error_message(
          "lscm", "piece " + std::to_string(c) + " is not a topological disc (Euler characteristic " +
                      std::to_string(euler[static_cast<size_t>(c)]) +
                      ", e.g. a tube or a surface with a hole): it would overlap itself in the plane, cut it first"));
    }
    const int p1 = farthest(b, farthest(b, b.front()));
    const int p0 = farthest(b, p1);
    farthest_[static_cast<size_t>(c)] = {p0, p1};
    pin_distance_[static_cast<size_t>(c)] = (mesh.V.row(p1) - mesh.V.row(p0)).norm();
  }
  // Past the Euler characteristic: a disc's boundary is one loop through vertices of two boundary edges each. A vertex
  // of more (the fans of a bowtie meeting there) or a second loop (two discs joined at a vertex, whose Euler
  // characteristic is 1 too) would leave a part free to turn about that vertex: a singular system.
  {
    std::vector<int> degree(static_cast<size_t>(nv), 0);
    DisjointSets loops(nv);
    for (int c = 0; c < nc; ++c) {
      const std::vector<int>& b = boundary[static_cast<size_t>(c)];
      for (size_t k = 0; k + 1 < b.size(); k += 2) {
        ++degree[static_cast<size_t>(b[k])];
        ++degree[static_cast<size_t>(b[k + 1])];
        loops.unite(b[k], b[k + 1]);
      }
    }
    for (int v = 0; v < nv; ++v) {
      if (degree[static_cast<size_t>(v)] > 2) {
        throw InvalidInput(error_message(
            "lscm", "vertex " + std::to_string(v) + " is pinched (" + std::to_string(degree[static_cast<size_t>(v)]) +
                        " boundary edges meet there: fans of triangles joined only at it), so piece " +
                        std::to_string(comp[static_cast<size_t>(v)]) +
                        " is not a topological disc: cut it first (automatic pieces do)"));
      }
    }
    for (int c = 0; c < nc; ++c) {
      const std::vector<int>& b = boundary[static_cast<size_t>(c)];
      for (size_t k = 2; k < b.size(); k += 2) {
        if (loops.find(b[k]) != loops.find(b[0])) {
          throw InvalidInput(
              error_message("lscm", "piece " + std::to_string(c) + " has more than one boundary loop (vertices " +
                                        std::to_string(b[0]) + " and " + std::to_string(b[k]) +
                                        " lie on different ones: a hole, or parts joined at a vertex), so it is not a "
                                        "topological disc: cut it first (automatic pieces do)"));
        }
      }
    }
  }

  // The pinned vertices and the unknowns (every other used vertex).
  std::vector<int> pin_index(static_cast<size_t>(nv), -1);
  pinned_.clear();
  if (pinned) {
    std::vector<int> per_piece(static_cast<size_t>(nc), 0);
    for (int p : *pinned) {
      if (p < 0 || p >= nv || comp[static_cast<size_t>(p)] < 0) {
        throw InvalidInput(error_message(
            "lscm", "pinned vertex " + std::to_string(p) + " is outside the mesh or in no triangle of positive area"));
      }
      if (pin_index[static_cast<size_t>(p)] >= 0)
        throw InvalidInput(error_message("lscm", "vertex " + std::to_string(p) + " is pinned twice"));
      pin_index[static_cast<size_t>(p)] = static_cast<int>(pinned_.size());
      pinned_.push_back(p);
      ++per_piece[static_cast<size_t>(comp[static_cast<size_t>(p)])];
    }
    for (int c = 0; c < nc; ++c) {
      if (per_piece[static_cast<size_t>(c)] < 2) {
        throw InvalidInput(error_message("lscm", "piece " + std::to_string(c) + " has " +
                                                     std::to_string(per_piece[static_cast<size_t>(c)]) +
                                                     " pinned vertices: it needs two at least"));
      }
    }
  } else {
    for (const auto& p : farthest_)
      for (int v : p) {
        pin_index[static_cast<size_t>(v)] = static_cast<int>(pinned_.size());
        pinned_.push_back(v);
      }
  }
  var_.assign(static_cast<size_t>(nv), -1);
  n_free_ = 0;
  for (int v = 0; v < nv; ++v)
    if (used[static_cast<size_t>(v)] && pin_index[static_cast<size_t>(v)] < 0) var_[static_cast<size_t>(v)] = n_free_++;

  // H_ff (its lower triangle: what the factorisation reads) and H_fp.
  std::vector<Eigen::Triplet<Complex>> ff, fp;
  if (factor) ff.reserve(static_cast<size_t>(nf) * 6);
  for_each_form_entry(mesh, area, keep, [&](int a, int b, Complex h) {
    const int ia = var_[static_cast<size_t>(a)];
    if (ia < 0) return;
    const int ib = var_[static_cast<size_t>(b)];
    if (ib < 0) {
      fp.emplace_back(ia, pin_index[static_cast<size_t>(b)], h);
    } else if (factor && ia >= ib) {
      ff.emplace_back(ia, ib, h);
    }
  });
  H_fp_.resize(n_free_, static_cast<Eigen::Index>(pinned_.size()));
  H_fp_.setFromTriplets(fp.begin(), fp.end());
  piece_ = std::move(piece);
  vertex_piece_ = std::move(comp);
  num_pieces_ = nc;
  if (!factor) return;
  factor_ = std::make_unique<Factor>();
  if (n_free_ > 0) {
    SparseC H(n_free_, n_free_);
    H.setFromTriplets(ff.begin(), ff.end());
    std::vector<Eigen::Triplet<Complex>>().swap(ff);  // freed before the factor is made (peak memory)
    H.prune(Complex(0, 0));                           // the cancelled couplings of interior edges
    if (!factor_->compute(H)) throw SolverError(error_message("lscm", "the system could not be factored"));
  }
}

MatrixX2d LscmSolver::default_pin_uv() const {
  MatrixX2d uv = MatrixX2d::Zero(static_cast<Eigen::Index>(pinned_.size()), 2);
  for (size_t i = 0; i < pinned_.size(); ++i) {
    const int c = vertex_piece_[static_cast<size_t>(pinned_[i])];
    if (pinned_[i] == farthest_[static_cast<size_t>(c)][1])
      uv(static_cast<Eigen::Index>(i), 0) = pin_distance_[static_cast<size_t>(c)];
  }
  return uv;
}

Eigen::VectorXcd LscmSolver::pin_values(const MatrixX2d& pin_uv) const {
  if (pin_uv.rows() != static_cast<Eigen::Index>(pinned_.size()) || !pin_uv.allFinite()) {
    throw InvalidInput(error_message("lscm", "pin positions: " + std::to_string(pin_uv.rows()) +
                                                 " finite rows expected " + std::to_string(pinned_.size())));
  }
  Eigen::VectorXcd zp(pin_uv.rows());
  for (Eigen::Index i = 0; i < pin_uv.rows(); ++i) zp[i] = Complex(pin_uv(i, 0), pin_uv(i, 1));
  return zp;
}

MatrixX2d LscmSolver::right_hand_side(const MatrixX2d& pin_uv) const {
  const Eigen::VectorXcd rhs = -(H_fp_ * pin_values(pin_uv));
  MatrixX2d b = MatrixX2d::Zero(num_vertices_, 2);
  for (int v = 0; v < num_vertices_; ++v) {
    const int i = var_[static_cast<size_t>(v)];
    if (i >= 0) b.row(v) << rhs[i].real(), rhs[i].imag();
  }
  return b;
}

MatrixX2d LscmSolver::solve(const MatrixX2d& pin_uv) const {
  const Eigen::VectorXcd zp = pin_values(pin_uv);
  if (!factor_) throw SolverError(error_message("lscm", "the system was not factored (LscmSolver::unfactored)"));
  MatrixX2d uv = MatrixX2d::Zero(num_vertices_, 2);
  for (Eigen::Index i = 0; i < pin_uv.rows(); ++i) uv.row(pinned_[static_cast<size_t>(i)]) = pin_uv.row(i);
  if (n_free_ == 0) return uv;
  const Eigen::VectorXcd rhs = -(H_fp_ * zp);
  bool ok = false;
  const Eigen::VectorXcd z = factor_->solve(rhs, ok);
  if (!ok || !z.allFinite()) throw SolverError(error_message("lscm", "the system could not be solved"));
  for (int v = 0; v < num_vertices_; ++v) {
    const int i = var_[static_cast<size_t>(v)];
    if (i >= 0) uv.row(v) << z[i].real(), z[i].imag();
  }
  return uv;
}

}  // namespace unfurl
