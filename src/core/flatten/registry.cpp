#include "core/flatten/registry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/revolution.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/mesh_growth.h"
#include "core/flatten/mesh/mesh_pieces.h"
#include "core/flatten/mesh/mesh_relax.h"
#include "core/io/text_tokens.h"
#include "core/mesh/orientation.h"

namespace unfurl {

namespace {

using Kind = MethodOption::Kind;
constexpr double kInf = INFINITY;

MethodOption number(std::string name, std::string help, double lo, double hi, bool lo_open,
                    std::function<double(const FlattenOptions&)> get,
                    std::function<void(FlattenOptions&, double)> set) {
  MethodOption o;
  o.name = std::move(name);
  o.help = std::move(help);
  o.min = lo;
  o.max = hi;
  o.min_open = lo_open;
  o.get = std::move(get);
  o.set = std::move(set);
  return o;
}

MethodOption integer(std::string name, std::string help, int lo, int hi,
                     std::function<double(const FlattenOptions&)> get,
                     std::function<void(FlattenOptions&, double)> set) {
  MethodOption o = number(std::move(name), std::move(help), lo, hi, false, std::move(get), std::move(set));
  o.kind = Kind::Integer;
  return o;
}

MethodOption choice(std::string name, std::string help, std::vector<std::string> choices,
                    std::function<double(const FlattenOptions&)> get,
                    std::function<void(FlattenOptions&, double)> set) {
  MethodOption o = number(std::move(name), std::move(help), 0, static_cast<double>(choices.size()) - 1, false,
                          std::move(get), std::move(set));
  o.kind = Kind::Choice;
  o.choices = std::move(choices);
  return o;
}

std::vector<MethodOption> piece_options() {
  MethodOption face_bound = number(
      "max-face-distortion",
      "meshes: the most isometric distortion max(d_p, 1/d_q) a face of a grown piece may take; a face the "
      "angle preserver places beyond it is unfolded, one beyond it either way is left to another piece "
      "(inf: no bound)",
      1, kInf, false, [](const FlattenOptions& f) { return f.pieces.grow.max_face_isometric; },
      [](FlattenOptions& f, double v) { f.pieces.grow.max_face_isometric = v; });
  face_bound.infinity = true;
  std::vector<MethodOption> o = {
      number(
          "threshold-left", "growth threshold on the left of the initial curve (Bennis' metric)", 0, kInf, false,
          [](const FlattenOptions& f) { return f.pieces.grow.threshold_left; },
          [](FlattenOptions& f, double v) { f.pieces.grow.threshold_left = v; }),
      number(
          "threshold-right", "growth threshold on the right of the initial curve", 0, kInf, false,
          [](const FlattenOptions& f) { return f.pieces.grow.threshold_right; },
          [](FlattenOptions& f, double v) { f.pieces.grow.threshold_right = v; }),
      choice(
          "auto-rule",
          "automatic initial curves: least mean geodesic curvature, or the largest piece (on meshes either: "
          "the free region's longest shortest path)",
          {"least-kg", "largest-piece"}, [](const FlattenOptions& f) { return static_cast<double>(f.pieces.rule); },
          [](FlattenOptions& f, double v) { f.pieces.rule = static_cast<AutoRule>(static_cast<int>(v)); }),
      choice(
          "parallels",
          "meshes: the parallel curves, bands of the geodesic distance from the initial curve by the heat "
          "method or by fast marching (transversals its steepest descent), or rings of the hop distance "
          "(docs/bennis_on_meshes.md)",
          {"heat", "hops", "marching"}, [](const FlattenOptions& f) { return static_cast<double>(f.pieces.parallels); },
          [](FlattenOptions& f, double v) { f.pieces.parallels = static_cast<ParallelsRule>(static_cast<int>(v)); }),
      face_bound,
  };
  for (MethodOption& m : o) m.piece = true;
  return o;
}

std::vector<MethodOption> relax_options() {
  using R = RelaxOptions;
  return {
      choice(
          "relaxation",
          "energy: local/global minimisation of a stated energy, converges; centroid: Bennis 4.2, the paper's rule, "
          "which diverges on curved pieces (docs/paper_notes.md)",
          {"centroid", "energy"}, [](const FlattenOptions& f) { return static_cast<double>(f.relax.relaxation); },
          [](FlattenOptions& f, double v) { f.relax.relaxation = static_cast<R::Relaxation>(static_cast<int>(v)); }),
      choice(
          "update", "centroid update: jacobi (the paper's), damped, gauss-seidel", {"jacobi", "damped", "gauss-seidel"},
          [](const FlattenOptions& f) { return static_cast<double>(f.relax.update); },
          [](FlattenOptions& f, double v) { f.relax.update = static_cast<R::Update>(static_cast<int>(v)); }),
      number(
          "omega", "damped update: weight of the new centroid", 0, 1, true,
          [](const FlattenOptions& f) { return f.relax.omega; },
          [](FlattenOptions& f, double v) { f.relax.omega = v; }),
      number(
          "variation-threshold", "centroid: stop when the dispersion changes by less than this share (4.2)", 0, kInf,
          false, [](const FlattenOptions& f) { return f.relax.variation_threshold; },
          [](FlattenOptions& f, double v) { f.relax.variation_threshold = v; }),
      integer(
          "max-iterations", "relaxation iterations at most (0: the development unrelaxed)", 0, 1000000,
          [](const FlattenOptions& f) { return f.relax.max_iterations; },
          [](FlattenOptions& f, double v) { f.relax.max_iterations = static_cast<int>(v); }),
      [] {
        MethodOption o = number(
            "divergence-factor", "centroid: diverged when the dispersion exceeds this times its lowest (inf: never)", 1,
            kInf, true, [](const FlattenOptions& f) { return f.relax.divergence_factor; },
            [](FlattenOptions& f, double v) { f.relax.divergence_factor = v; });
        o.infinity = true;
        return o;
      }(),
      integer(
          "divergence-patience", "centroid: diverged after this many rises in a row (0: never)", 0, 1000000,
          [](const FlattenOptions& f) { return f.relax.divergence_patience; },
          [](FlattenOptions& f, double v) { f.relax.divergence_patience = static_cast<int>(v); }),
      number(
          "energy-tolerance", "energy: stop when the energy falls by less than this share", 0, kInf, false,
          [](const FlattenOptions& f) { return f.relax.energy_tolerance; },
          [](FlattenOptions& f, double v) { f.relax.energy_tolerance = v; }),
  };
}

std::vector<MethodOption> arap_options() {
  return {
      integer(
          "max-iterations", "local/global iterations at most (0: the lscm start)", 0, 1000000,
          [](const FlattenOptions& f) { return f.arap.max_iterations; },
          [](FlattenOptions& f, double v) { f.arap.max_iterations = static_cast<int>(v); }),
      number(
          "energy-tolerance", "stop when the energy falls by less than this share", 0, kInf, false,
          [](const FlattenOptions& f) { return f.arap.energy_tolerance; },
          [](FlattenOptions& f, double v) { f.arap.energy_tolerance = v; }),
  };
}

std::vector<MethodOption> flipfree_options() {
  return {
      integer(
          "max-iterations", "Newton steps at most (0: the Tutte start, scaled)", 0, 1000000,
          [](const FlattenOptions& f) { return f.flipfree.max_iterations; },
          [](FlattenOptions& f, double v) { f.flipfree.max_iterations = static_cast<int>(v); }),
      number(
          "energy-tolerance",
          "stop when, two steps in a row, neither the energy's decrease nor the decrease still to come (the "
          "geometric series of the last two) exceeds this share of its excess over an isometry (4 x area)",
          0, kInf, false, [](const FlattenOptions& f) { return f.flipfree.energy_tolerance; },
          [](FlattenOptions& f, double v) { f.flipfree.energy_tolerance = v; }),
  };
}

// The automatic pieces of the mesh methods (auto_pieces.h), on meshes; sampled surfaces are opened
// into one disc (open_grid.h) and flattened in one piece.
std::vector<MethodOption> chart_options() {
  using A = AutoPiecesOptions;
  MethodOption limit = number(
      "max-distortion",
      "meshes, --pieces auto: the most mean isometric distortion max(d_p, 1/d_q) of a piece (inf: split only "
      "what folds or overlaps)",
      1, kInf, false, [](const FlattenOptions& f) { return f.charts.max_distortion; },
      [](FlattenOptions& f, double v) { f.charts.max_distortion = v; });
  limit.infinity = true;
  return {
      choice(
          "pieces",
          "meshes: auto cuts any mesh into disc pieces, each flip-free, not overlapping itself and under "
          "--max-distortion (a clean disc stays whole); one is one piece per part, closed parts and non-discs "
          "refused, folds kept (and reported)",
          {"auto", "one"}, [](const FlattenOptions& f) { return static_cast<double>(f.charts.mode); },
          [](FlattenOptions& f, double v) { f.charts.mode = static_cast<A::Mode>(static_cast<int>(v)); }),
      limit,
  };
}

// Every method but catmull: the seams of its pieces (and of a piece with itself) at their 3D lengths.
std::vector<MethodOption> seam_options() {
  return {choice(
      "match-seams",
      "re-solve each piece (ARAP, both sides of each seam edge held at one length, each seam at its 3D length) so that "
      "mating seams have equal flat lengths, equal to the surface's; never folds a piece (docs/match_seams.md)",
      {"off", "on"}, [](const FlattenOptions& f) { return f.seams.match ? 1.0 : 0.0; },
      [](FlattenOptions& f, double v) { f.seams.match = v != 0; })};
}

// A mesh method's flattening of a mesh: its one piece per part, or automatic pieces of it.
Flattening mesh_method(const TriMesh& mesh, const std::string& name, const FlattenOptions& o,
                       const std::function<Flattening(const TriMesh&)>& one, const PieceFlattener& piece) {
  if (o.charts.mode == AutoPiecesOptions::Mode::One) return one(mesh);
  return flatten_auto_pieces(mesh, name, piece, o.charts, find_method(name).options_identity(o));
}

template <typename... Lists>
std::vector<MethodOption> join(Lists... lists) {
  std::vector<MethodOption> out;
  (out.insert(out.end(), lists.begin(), lists.end()), ...);
  return out;
}

// A piece method: the piece driver over its developer, laid out and assembled as charts.
// On meshes (when `mesh_develop` is given): the mesh piece driver over its developer (mesh_pieces.h).
MethodInfo piece_method(std::string name, std::string doc, std::vector<MethodOption> options,
                        std::function<DevelopFn(const FlattenOptions&)> develop,
                        std::function<DevelopFn(const FlattenOptions&)> probe,
                        std::function<MeshDevelopFn(const FlattenOptions&)> mesh_develop = {}) {
  MethodInfo m;
  m.name = std::move(name);
  m.doc = std::move(doc);
  m.grids = true;
  m.pieces = true;
  m.options = join(piece_options(), std::move(options), seam_options());
  m.develop = develop;
  m.probe = probe ? probe : develop;
  m.on_grid = [name = m.name, develop, probe = m.probe](const SampledGrid& g, const FlattenOptions& o) {
    if (!o.pieces.mesh_curves.empty())
      throw InvalidInput(error_message("curve " + describe_mesh_curve(o.pieces.mesh_curves.front()),
                                       "vertex and point curves need a mesh; on a parametric surface give u=I or v=J"));
    return grid_flattening(g, flatten_pieces(g, develop(o), o.pieces, probe(o)), name,
                           find_method(name).options_identity(o));
  };
  if (mesh_develop) {
    m.meshes = true;
    m.on_mesh = [name = m.name, mesh_develop](const TriMesh& mesh, const FlattenOptions& o) {
      const MeshGraph g = mesh_graph(mesh);
      return mesh_pieces_flattening(mesh, flatten_mesh_pieces(g, mesh_develop(o), o.pieces), name,
                                    find_method(name).options_identity(o));
    };
  }
  return m;
}

std::vector<MethodInfo> make_methods() {
  std::vector<MethodInfo> all;
  {
    MethodInfo m;
    m.name = "catmull";
    m.doc = "parameter-space mapping onto a rectangle (Catmull), the baseline";
    m.grids = m.meshes = true;
    m.on_grid = [](const SampledGrid& g, const FlattenOptions&) { return flatten_catmull(g); };
    m.on_mesh = [](const TriMesh& mesh, const FlattenOptions&) {
      if (!mesh.has_uv())
        throw InvalidInput(
            error_message("catmull", "needs a parametric surface or a mesh with texture coordinates (vt)"));
      return single_chart_flattening(
          "catmull", mesh, false, {"catmull on a mesh uses the mesh's own texture coordinates as its parameter space"});
    };
    all.push_back(std::move(m));
  }
  all.push_back(piece_method("revolution",
                             "Bennis 2.2: initial curve and its transversals onto orthogonal straight lines", {},
                             [](const FlattenOptions&) -> DevelopFn {
                               return [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m,
                                         const GrowOptions& o) { return develop_revolution(g, c, m, o); };
                             },
                             {}));
  all.back().mesh_refusal =
      "needs a surface of revolution's isoparametric grid (its transversals map onto orthogonal straight lines), "
      "which a mesh does not have; use geodesic or relax";
  all.push_back(piece_method(
      "geodesic", "Bennis 3: geodesic curvature and chord lengths kept, grown left and right", {},
      [](const FlattenOptions&) -> DevelopFn {
        return [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
          return develop_geodesic(g, c, m, o);
        };
      },
      {},
      [](const FlattenOptions& f) -> MeshDevelopFn {
        // One maker per flattening: the heat method is factored once per mesh.
        return [par = std::make_shared<ParallelsMaker>(f.pieces.parallels)](
                   const MeshGraph& g, const std::vector<int>& c, const std::vector<unsigned char>& free,
                   const GrowOptions& o) { return grow_mesh_piece(g, c, free, o, *par); };
      }));
  all.push_back(piece_method(
      "relax", "Bennis 4: angles kept at every processed neighbour (centroid), then relaxation", relax_options(),
      [](const FlattenOptions& f) -> DevelopFn {
        return [relax = f.relax](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
          return develop_relax(g, c, m, o, relax);
        };
      },
      [](const FlattenOptions&) -> DevelopFn {
        return [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
          return develop_centroid(g, c, m, o);
        };
      },
      [](const FlattenOptions& f) -> MeshDevelopFn {
        if (f.relax.relaxation == RelaxOptions::Relaxation::Centroid)
          throw InvalidInput(error_message("--relaxation centroid",
                                           "the centroid rule (Bennis 4.2) is a grid stencil with no mesh form; on "
                                           "a mesh relax uses --relaxation energy"));
        return [relax = f.relax, par = std::make_shared<ParallelsMaker>(f.pieces.parallels)](
                   const MeshGraph& g, const std::vector<int>& c, const std::vector<unsigned char>& free,
                   const GrowOptions& o) {
          const auto t0 = std::chrono::steady_clock::now();
          MeshPiece p = relax_mesh_piece(g, grow_mesh_piece(g, c, free, o, *par), relax);
          p.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          return p;
        };
      }));
  {
    MethodInfo m;
    m.name = "lscm";
    // The Hermitian system and its factor (lscm_solver.h), the mesh, output and checks: `unfurl flatten`
    // of the opened hemisphere peaked at 141 MB with 50 177 vertices and 1060 MB with 499 850
    // (bench/README.md, "Every mesh method"), 2.1 kB per vertex between the two.
    m.bytes_per_vertex = 2200;
    m.doc =
        "least squares conformal maps (Levy et al. 2002, as libigl, CGAL, Blender); on meshes automatic disc pieces "
        "(--pieces)";
    m.grids = m.meshes = true;
    m.options = join(chart_options(), seam_options());
    m.on_grid = [](const SampledGrid& g, const FlattenOptions&) { return flatten_lscm(g); };
    m.on_mesh = [](const TriMesh& mesh, const FlattenOptions& o) {
      return mesh_method(
          mesh, "lscm", o, [](const TriMesh& x) { return flatten_lscm(x); },
          [](const TriMesh& x) {
            return PieceUv{lscm_solve(x).uv, 0, true};
          });
    };
    all.push_back(std::move(m));
  }
  {
    MethodInfo m;
    m.name = "arap";
    // Its peak is the LSCM start's (the Laplacian is factored after LSCM's factor is freed): 140 MB
    // at 50 177 vertices, 1060 MB at 499 850 (bench/README.md, "Every mesh method").
    m.bytes_per_vertex = 2200;
    m.doc =
        "as-rigid-as-possible (Liu et al. 2008, as CGAL, libigl), local/global from a start solved with its own factor "
        "(lscm where that folds); on meshes automatic disc "
        "pieces (--pieces)";
    m.grids = m.meshes = true;
    m.options = join(arap_options(), chart_options(), seam_options());
    m.on_grid = [](const SampledGrid& g, const FlattenOptions& o) {
      // Sampled surfaces keep the LSCM start: on the torus cut open the one-factor start ends
      // without a flipped triangle but overlapping itself where the LSCM start flips one (both
      // reported), and Table 1's figures for ARAP on grids are the LSCM start's.
      ArapOptions a = o.arap;
      if (a.start == ArapStart::Automatic) a.start = ArapStart::Lscm;
      return flatten_arap(g, a);
    };
    m.on_mesh = [](const TriMesh& mesh, const FlattenOptions& o) {
      ArapOptions piece = o.arap;
      piece.progress = nullptr;  // one piece of many: the bar would run back and forth
      // Automatic pieces are nearly developable (under --max-distortion), where LSCM is close to
      // ARAP's answer and the one-factor start far from it: on bunny00 it took 34 s instead of 9.5 s
      // and left 3 pieces at the 1000-iteration cap (bench/README.md, "Fifth pass").
      if (piece.start == ArapStart::Automatic) piece.start = ArapStart::Lscm;
      return mesh_method(
          mesh, "arap", o, [&o](const TriMesh& x) { return flatten_arap(x, o.arap); },
          [piece](const TriMesh& x) {
            ArapResult r = arap_solve(x, piece);
            return PieceUv{std::move(r.uv), r.iterations, r.converged};
          });
    };
    all.push_back(std::move(m));
  }
  {  // The length-area energy of Azariadis and Sapidis 2005 (section 5.1), lae.h.
    MethodInfo m;
    m.name = "lae";
    m.bytes_per_vertex = 6000;  // the Gauss-Newton system (2 unknowns a vertex) and its Cholesky factor
    m.doc =
        "length-area energy (Azariadis and Sapidis 2005, eqs. 38-40), Gauss-Newton then exact Newton steps without "
        "flips from tutte or lscm";
    m.grids = m.meshes = true;
    m.options = {
        number(
            "alpha",
            "weight a of the length term against the signed-area term (eq. 38; the paper: 0.5, 0.2 on "
            "curved surfaces)",
            0, 1, true, [](const FlattenOptions& f) { return f.lae.alpha; },
            [](FlattenOptions& f, double v) { f.lae.alpha = v; }),
        integer(
            "max-iterations", "Newton iterations at most per piece (0: the start)", 0, 1000000,
            [](const FlattenOptions& f) { return f.lae.max_iterations; },
            [](FlattenOptions& f, double v) { f.lae.max_iterations = static_cast<int>(v); }),
        number(
            "tolerance", "stop when a Newton step predicts a decrease below this share of the energy", 0, kInf, false,
            [](const FlattenOptions& f) { return f.lae.tolerance; },
            [](FlattenOptions& f, double v) { f.lae.tolerance = v; }),
        choice(
            "start", "flip-free start: auto (lscm when it has no flip and a lower energy, else tutte), tutte, lscm",
            {"auto", "tutte", "lscm"}, [](const FlattenOptions& f) { return static_cast<double>(f.lae.start); },
            [](FlattenOptions& f, double v) { f.lae.start = static_cast<LaeOptions::Start>(static_cast<int>(v)); }),
    };
    m.on_grid = [](const SampledGrid& g, const FlattenOptions& o) { return flatten_lae(g, o.lae); };
    m.options = join(m.options, chart_options(), seam_options());
    m.on_mesh = [](const TriMesh& mesh, const FlattenOptions& o) {
      LaeOptions piece = o.lae;
      piece.progress = nullptr;  // one piece of many: the bar would run back and forth
      return mesh_method(
          mesh, "lae", o, [&o](const TriMesh& x) { return flatten_lae(x, o.lae); },
          [piece](const TriMesh& x) {
            LaeResult r = lae_solve(x, piece);
            return PieceUv{std::move(r.uv), r.iterations, r.converged};
          });
    };
    all.push_back(std::move(m));
  }
  {
    MethodInfo m;
    m.name = "flipfree";
    m.bytes_per_vertex = 6000;  // the Newton system (2 unknowns a vertex) and its Cholesky factor
    m.doc = "symmetric Dirichlet from Tutte by projected Newton (Smith and Schaefer 2015): one disc, never a flip";
    m.grids = m.meshes = true;
    m.options = join(flipfree_options(), chart_options(), seam_options());
    m.on_grid = [](const SampledGrid& g, const FlattenOptions& o) { return flatten_flipfree(g, o.flipfree); };
    m.on_mesh = [](const TriMesh& mesh, const FlattenOptions& o) {
      return mesh_method(
          mesh, "flipfree", o, [&o](const TriMesh& x) { return flatten_flipfree(x, o.flipfree); },
          [opts = o.flipfree](const TriMesh& x) {
            FlipFreeResult r = flip_free_solve(x, opts);
            return PieceUv{std::move(r.uv), r.iterations, r.converged};
          });
    };
    all.push_back(std::move(m));
  }
  return all;
}

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

std::string MethodOption::format(const FlattenOptions& opts) const {
  const double v = get(opts);
  if (kind == Kind::Choice) return choices.at(static_cast<size_t>(v));
  return number_text(v);
}

std::string MethodOption::range_text() const {
  if (kind == Kind::Choice) {
    std::string s;
    for (const std::string& c : choices) s += (s.empty() ? "" : "|") + c;
    return s;
  }
  return std::string(min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) +
         (std::isinf(max) && !infinity ? ")" : "]");
}

bool MethodOption::allows(double v) const {
  if (std::isnan(v)) return false;
  if (kind != Kind::Number && v != std::floor(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  return std::isinf(max) ? v < kInf || infinity : v <= max;
}

const MethodOption* MethodInfo::option(const std::string& n) const {
  for (const MethodOption& o : options)
    if (o.name == n) return &o;
  return nullptr;
}

std::uint64_t MethodInfo::options_identity(const FlattenOptions& opts) const {
  IdentityHash h;
  for (const MethodOption& o : options)
    if (!o.piece) h.add(o.name).add(o.get(opts));  // piece options change the rectangle, already in the id
  return h.value();
}

const std::vector<MethodInfo>& flatten_methods() {
  static const std::vector<MethodInfo> kMethods = make_methods();
  return kMethods;
}

const MethodInfo& find_method(const std::string& name) {
  for (const MethodInfo& m : flatten_methods())
    if (m.name == name) return m;
  std::string list;
  for (const MethodInfo& m : flatten_methods()) list += (list.empty() ? "" : ", ") + m.name;
  throw InvalidInput(error_message("--method " + name, "unknown method (methods: " + list + ")"));
}

std::vector<std::string> all_option_names() {
  std::vector<std::string> out;
  for (const MethodInfo& m : flatten_methods())
    for (const MethodOption& o : m.options)
      if (std::find(out.begin(), out.end(), o.name) == out.end()) out.push_back(o.name);
  return out;
}

void set_method_option(const MethodInfo& method, const std::string& name, const std::string& text,
                       FlattenOptions& opts) {
  const MethodOption* o = method.option(name);
  if (!o) {
    std::string list;
    for (const MethodOption& m : method.options) list += (list.empty() ? "--" : ", --") + m.name;
    throw InvalidInput(
        error_message("--" + name, "not an option of method " + method.name + " (" +
                                       (list.empty() ? std::string("it takes none") : "its options: " + list) + ")"));
  }
  double v = NAN;
  if (o->kind == Kind::Choice) {
    for (size_t k = 0; k < o->choices.size(); ++k)
      if (o->choices[k] == text) v = static_cast<double>(k);
    if (std::isnan(v))
      throw InvalidInput(error_message("--" + name, "'" + text + "' is not one of " + o->range_text()));
  } else {
    // Decimal only (from_chars takes no "0x"); "inf" where the option allows it, never nan.
    const bool inf_ok = o->infinity && text == "inf";
    if (inf_ok) v = INFINITY;
    if (!inf_ok && (!text::parse_double(text, v) || !std::isfinite(v)))
      throw InvalidInput(error_message("--" + name, "'" + text + "' is not a finite number"));
    if (!o->allows(v))
      throw InvalidInput(error_message("--" + name, "'" + text + "' is not " +
                                                        (o->kind == Kind::Integer ? "an integer" : "a number") +
                                                        " in " + o->range_text()));
  }
  o->set(opts, v);
}

DevelopFn develop_function(const std::string& method, const FlattenOptions& opts) {
  const MethodInfo& info = find_method(method);
  if (!info.develop) throw InvalidInput(error_message(method, "is not a piecewise grid method"));
  return info.develop(opts);
}

Flattening flatten_grid(const SampledGrid& g, const std::string& method, const FlattenOptions& opts) {
  const MethodInfo& info = find_method(method);
  if (!info.on_grid) throw InvalidInput(error_message(method, "does not work on sampled surfaces"));
  Flattening f = info.on_grid(g, opts);
  return opts.seams.match ? match_seams(f, opts.seams) : f;
}

Flattening flatten_mesh(const TriMesh& m, const std::string& method, const FlattenOptions& opts) {
  const MethodInfo& info = find_method(method);
  if (!info.on_mesh) throw InvalidInput(error_message(method, info.mesh_refusal));
  // Faces that disagree with their neighbours would fold in any flattening: orient each connected
  // part as most of its faces are (a non-orientable part is refused), and say so.
  Flattening f;
  if (faces_to_reorient(m, method).empty()) {
    f = info.on_mesh(m, opts);  // no copy when consistent
  } else {
    TriMesh oriented = m;
    const OrientationFix fix = orient_consistently(oriented, method);
    f = info.on_mesh(oriented, opts);
    f.notes.push_back("input: " + std::to_string(fix.flipped) +
                      " face(s) re-oriented to agree with their neighbours (the input's orientation was inconsistent)");
  }
  return opts.seams.match ? match_seams(f, opts.seams) : f;
}

}  // namespace unfurl
