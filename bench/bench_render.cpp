// Offscreen renderer benchmarks (issue 5), unfurl_render_bench: at 1280x720 on OSMesa (llvmpipe),
// for torus meshes of about 10k, 100k and 1M triangles (sampled grid, Catmull parameter UVs in mm,
// a per-face heat field d_p/d_q and 8 pieces as bands of grid rows), the wall time of
// (a) one frame of the split and of the heat view with buffers already uploaded (glFinish included),
//     against a frame of a 2-triangle mesh (the fixed cost: clear, MSAA resolve, HUD),
// (b) the one-time upload of a mesh (MeshBuffers construction + glFinish),
// (c) re-flattening one piece: MeshBuffers::update_uv + update_face_scalar on its range, against the
//     same updates over the whole mesh and against a fresh upload,
// (d) the viewer's way (one MeshBuffers per piece): a frame drawing the 8 piece buffers, against the
//     frame of one buffer, and the upload of one piece whose triangles changed (a new MeshBuffers of
//     its own mesh), against the upload of the whole mesh.
// Wall time (UseRealTime): llvmpipe rasterises on its own threads. Tables: bench/run_benchmarks.sh.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/affine_distortion.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/piece_meshes.h"
#include "core/flatten/grid/catmull.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace {

using namespace unfurl;
using namespace unfurl::render;

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kPieces = 8;

// Grid sides n with 2 (n-1)^2 triangles: 10082, 100352, 999698.
constexpr int kSides[] = {72, 225, 708};

// A torus grid with Catmull's UVs (mm), its heat field and its pieces (bands of grid rows i).
struct TestMesh {
  SampledGrid grid;
  TriMesh mesh;
  MeshFields fields;
  // Piece p covers UV rows [uv_first[p], uv_first[p+1]) and faces [face_first[p], face_first[p+1]).
  int uv_first[kPieces + 1] = {};
  int face_first[kPieces + 1] = {};
};

TestMesh make_test_mesh(int n) {
  TestMesh t;
  t.grid = sample_grid(*make_builtin_surface("torus"), n, n);
  t.mesh = assembled_mesh(flatten_catmull(t.grid));
  const AffineDistortion d = affine_distortion(t.mesh);
  t.fields.face_scalar = d.dp.cwiseQuotient(d.dq);
  const int quads_per_row = n - 1;
  t.fields.piece.resize(t.mesh.num_faces());
  for (int p = 0; p <= kPieces; ++p) {
    const int i = p * quads_per_row / kPieces;  // piece p: quads with rows i in [i_p, i_{p+1})
    t.uv_first[p] = i * n;
    t.face_first[p] = 2 * quads_per_row * i;
  }
  t.uv_first[kPieces] = n * n;  // the last piece takes the last grid row too
  for (int p = 0; p < kPieces; ++p)
    for (int f = t.face_first[p]; f < t.face_first[p + 1]; ++f) t.fields.piece[f] = p;
  return t;
}

Scene make_scene(ViewMode mode, const MeshBuffers& catmull, const MeshBuffers& flat) {
  Scene s;
  s.mode = mode;
  s.catmull = &catmull;
  s.flat = {PlacedMesh{&flat}};
  s.texture.square = 10;
  s.catmull_square = 10;
  s.heat.title = "d_p / d_q";
  const double aspect = mode == ViewMode::split ? 0.5 * kWidth / kHeight : double(kWidth) / kHeight;
  s.camera = OrbitCamera::framing(flat.bounds(), aspect, -0.9, 0.45);
  return s;
}

// The test mesh's pieces as the viewer holds them: one mesh and one MeshFields each, with the whole
// mesh's normals.
struct TestPieces {
  std::vector<PieceMesh> parts;
  std::vector<MeshFields> fields;
};

TestPieces make_test_pieces(const TestMesh& t) {
  Flattening flat = single_chart_flattening("catmull", t.mesh, true);
  flat.piece = t.fields.piece;
  flat.num_pieces = kPieces;
  TestPieces out;
  out.parts = split_pieces(flat);
  const MatrixX3d normals = area_weighted_normals(t.mesh);
  for (const PieceMesh& p : out.parts) {
    MeshFields f;
    f.piece = Eigen::VectorXi::Constant(p.mesh.num_faces(), p.piece);
    f.face_scalar.resize(static_cast<Eigen::Index>(p.faces.size()));
    for (size_t i = 0; i < p.faces.size(); ++i)
      f.face_scalar[static_cast<Eigen::Index>(i)] = t.fields.face_scalar[p.faces[i]];
    f.vertex_normal.resize(static_cast<Eigen::Index>(p.vertices.size()), 3);
    for (size_t i = 0; i < p.vertices.size(); ++i)
      f.vertex_normal.row(static_cast<Eigen::Index>(i)) = normals.row(p.vertices[i]);
    out.fields.push_back(std::move(f));
  }
  return out;
}

void set_counters(benchmark::State& state, const TriMesh& m) { state.counters["triangles"] = m.num_faces(); }

// (a) One frame with everything on the GPU.
void frame(benchmark::State& state, OsmesaContext& ctx, Renderer& renderer, ViewMode mode, int n) {
  const TestMesh t = make_test_mesh(n);
  const MeshBuffers catmull(t.mesh), flat(t.mesh, t.fields);
  const Scene s = make_scene(mode, catmull, flat);
  render_scene(renderer, s, ctx.target());  // first frame: shader and MSAA buffer warm-up
  glFinish();
  for (auto _ : state) {
    render_scene(renderer, s, ctx.target());
    glFinish();
  }
  set_counters(state, t.mesh);
}

// (a) baseline: the same views of a 2-triangle square.
void frame_baseline(benchmark::State& state, OsmesaContext& ctx, Renderer& renderer, ViewMode mode) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 2, 1, 3;
  m.UV = m.V.leftCols<2>();
  m.FUV = m.F;
  MeshFields fields;
  fields.face_scalar = Eigen::Vector2d(0.0, 1.0);
  const MeshBuffers catmull(m), flat(m, fields);
  const Scene s = make_scene(mode, catmull, flat);
  render_scene(renderer, s, ctx.target());
  glFinish();
  for (auto _ : state) {
    render_scene(renderer, s, ctx.target());
    glFinish();
  }
  set_counters(state, m);
}

// (b) One-time upload of the flat mesh with its fields (CPU mirrors, adjacency, normals, outline, GL).
// Times MeshBuffers(mesh, fields) + glFinish, the previous buffers freed outside the timing.
void time_uploads(benchmark::State& state, const TriMesh& mesh, const MeshFields& fields) {
  std::optional<MeshBuffers> buf;
  for (auto _ : state) {
    state.PauseTiming();
    buf.reset();
    glFinish();
    state.ResumeTiming();
    buf.emplace(mesh, fields);
    glFinish();
  }
}

void upload(benchmark::State& state, int n) {
  const TestMesh t = make_test_mesh(n);
  time_uploads(state, t.mesh, t.fields);
  set_counters(state, t.mesh);
}

// (c) Re-flattening: new UVs and heat values for one piece (all = true: for every piece at once).
void update(benchmark::State& state, int n, bool all) {
  const TestMesh t = make_test_mesh(n);
  MeshBuffers buf(t.mesh, t.fields);
  const int p = kPieces / 2;
  const int uv0 = all ? 0 : t.uv_first[p], uv1 = all ? t.uv_first[kPieces] : t.uv_first[p + 1];
  const int f0 = all ? 0 : t.face_first[p], f1 = all ? t.face_first[kPieces] : t.face_first[p + 1];
  MatrixX2d uv = t.mesh.UV;  // every row, the piece's rows [uv0, uv1) changing
  Eigen::VectorXd heat = t.fields.face_scalar.segment(f0, f1 - f0);
  double sign = 1;
  for (auto _ : state) {
    sign = -sign;  // a different flattening each time: the piece mirrored back and forth
    uv.middleRows(uv0, uv1 - uv0).col(0) *= -1.0;
    heat.array() += sign * 1e-3;
    buf.update_uv(uv, uv0, uv1 - uv0);
    buf.update_face_scalar(f0, heat);
    glFinish();
  }
  set_counters(state, t.mesh);
  state.counters["uv_rows"] = uv1 - uv0;
  state.counters["faces_updated"] = f1 - f0;
}

// (d) One frame of the 8 piece buffers, as the viewer draws a flattening.
void frame_pieces(benchmark::State& state, OsmesaContext& ctx, Renderer& renderer, ViewMode mode, int n) {
  const TestMesh t = make_test_mesh(n);
  const TestPieces tp = make_test_pieces(t);
  const MeshBuffers catmull(t.mesh);
  std::vector<std::unique_ptr<MeshBuffers>> bufs;
  for (size_t k = 0; k < tp.parts.size(); ++k)
    bufs.push_back(std::make_unique<MeshBuffers>(tp.parts[k].mesh, tp.fields[k]));
  Scene s = make_scene(mode, catmull, *bufs[0]);
  s.flat.clear();
  for (size_t k = 0; k < bufs.size(); ++k)
    s.flat.push_back({bufs[k].get(), Eigen::Vector2d::Zero(), static_cast<int>(k)});
  s.camera = OrbitCamera::framing(
      bounds(s.flat), mode == ViewMode::split ? 0.5 * kWidth / kHeight : double(kWidth) / kHeight, -0.9, 0.45);
  render_scene(renderer, s, ctx.target());
  glFinish();
  for (auto _ : state) {
    render_scene(renderer, s, ctx.target());
    glFinish();
  }
  set_counters(state, t.mesh);
}

// (d) Upload of one piece whose triangles changed: a new MeshBuffers of its own mesh.
void upload_piece(benchmark::State& state, int n) {
  const TestMesh t = make_test_mesh(n);
  const TestPieces tp = make_test_pieces(t);
  const size_t p = kPieces / 2;
  time_uploads(state, tp.parts[p].mesh, tp.fields[p]);
  set_counters(state, t.mesh);
  state.counters["faces_uploaded"] = tp.parts[p].mesh.num_faces();
}

}  // namespace

// Large blocks are otherwise mmap'd fresh and returned at every free (see bench_main.cpp).
int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  OsmesaContext ctx(kWidth, kHeight);
  Renderer renderer;  // default options, as `unfurl render`: 4x MSAA
  const GlInfo info = gl_info();
  benchmark::AddCustomContext("gl_renderer", info.renderer);
  benchmark::AddCustomContext("gl_version", info.version);
  benchmark::AddCustomContext("msaa_samples", std::to_string(renderer.msaa_samples()));
  benchmark::AddCustomContext("viewport", std::to_string(kWidth) + "x" + std::to_string(kHeight));
  const char* lp = std::getenv("LP_NUM_THREADS");
  benchmark::AddCustomContext("LP_NUM_THREADS", lp ? lp : "unset");

  auto reg = [](const std::string& name, auto&& fn) {
    // min of the repetitions beside the median: on a shared machine the least disturbed run.
    benchmark::RegisterBenchmark(name.c_str(), fn)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
  };
  for (const ViewMode mode : {ViewMode::split, ViewMode::heat}) {
    const std::string v = view_mode_name(mode);
    reg("BM_FrameBaseline/" + v,
        [&ctx, &renderer, mode](benchmark::State& s) { frame_baseline(s, ctx, renderer, mode); });
    for (const int n : kSides) {
      reg("BM_Frame/" + v + "/" + std::to_string(n),
          [&ctx, &renderer, mode, n](benchmark::State& s) { frame(s, ctx, renderer, mode, n); });
      reg("BM_FramePieces/" + v + "/" + std::to_string(n),
          [&ctx, &renderer, mode, n](benchmark::State& s) { frame_pieces(s, ctx, renderer, mode, n); });
    }
  }
  for (const int n : kSides) {
    reg("BM_Upload/" + std::to_string(n), [n](benchmark::State& s) { upload(s, n); });
    reg("BM_UpdatePiece/" + std::to_string(n), [n](benchmark::State& s) { update(s, n, false); });
    reg("BM_UpdateAll/" + std::to_string(n), [n](benchmark::State& s) { update(s, n, true); });
    reg("BM_UploadPiece/" + std::to_string(n), [n](benchmark::State& s) { upload_piece(s, n); });
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
