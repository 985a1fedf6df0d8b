#include "core/curves/cut_along_curves.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "core/error.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "core/io/io_test_helpers.h"
#include "core/io/mesh_file.h"
#include "core/mesh/topology.h"
#include "support/small_meshes.h"
#include "support/test_curves.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using Eigen::Vector3d;
using test::icosphere;
using test::plane_section;

// The open curve of the straight segment p-q on a planar mesh (z = 0): a face point at each end
// and the crossing of every edge between, in order.
SurfaceCurve straight_curve(const TriMesh& m, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const auto xy = [&](int v) { return Eigen::Vector2d(m.V(v, 0), m.V(v, 1)); };
  const auto face_point = [&](const Eigen::Vector2d& x) {
    for (int f = 0; f < m.num_faces(); ++f) {
      const Eigen::Vector2d a = xy(m.F(f, 0)), b = xy(m.F(f, 1)), c = xy(m.F(f, 2));
      const double A = cross(b - a, c - a);
      const Vector3d bary(cross(b - x, c - x) / A, cross(c - x, a - x) / A, cross(a - x, b - x) / A);
      if (bary.minCoeff() > 0) return SurfacePoint::in_face(f, bary);
    }
    ADD_FAILURE() << "no face holds the point";
    return SurfacePoint{};
  };
  std::vector<std::pair<double, SurfacePoint>> pts = {{0.0, face_point(p)}, {1.0, face_point(q)}};
  const EdgeTopology topo = edge_topology(m);
  const Eigen::Vector2d d = q - p;
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    const Eigen::Vector2d xa = xy(a), ed = xy(b) - xa;
    const double den = cross(d, ed);
    if (den == 0) continue;
    const double s = cross(xa - p, ed) / den, t = cross(xa - p, d) / den;
    if (s > 0 && s < 1 && t > 0 && t < 1) pts.push_back({s, SurfacePoint::on_edge(a, b, t)});
  }
  std::sort(pts.begin(), pts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  SurfaceCurve curve{"line", false, {}};
  for (const auto& [s, pt] : pts) curve.points.push_back(pt);
  return curve;
}

double face_area(const TriMesh& m, int f) {
  const Vector3d a = m.V.row(m.F(f, 0)).transpose(), b = m.V.row(m.F(f, 1)).transpose(),
                 c = m.V.row(m.F(f, 2)).transpose();
  return 0.5 * (b - a).cross(c - a).norm();
}

double area(const TriMesh& m, const std::vector<int>& faces) {
  double s = 0;
  for (int f : faces) s += face_area(m, f);
  return s;
}

double total_area(const TriMesh& m) {
  double s = 0;
  for (int f = 0; f < m.num_faces(); ++f) s += face_area(m, f);
  return s;
}

// The area of the part of m where n_i.x >= c_i for every half-space (n_i, c_i): each triangle
// clipped by the planes (Sutherland-Hodgman), independently of the cut.
double clipped_area(const TriMesh& m, const std::vector<std::pair<Vector3d, double>>& halfspaces) {
  double total = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    std::vector<Vector3d> poly;
    for (int k = 0; k < 3; ++k) poly.push_back(m.V.row(m.F(f, k)).transpose());
    for (const auto& [n, c] : halfspaces) {
      std::vector<Vector3d> out;
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vector3d &a = poly[i], &b = poly[(i + 1) % poly.size()];
        const double sa = n.dot(a) - c, sb = n.dot(b) - c;
        if (sa >= 0) out.push_back(a);
        if ((sa >= 0) != (sb >= 0)) out.push_back(a + sa / (sa - sb) * (b - a));
      }
      poly = out;
    }
    for (size_t i = 1; i + 1 < poly.size(); ++i) total += 0.5 * (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]).norm();
  }
  return total;
}

Vector3d centroid(const TriMesh& m, int f) {
  return (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3;
}

// The piece whose first face's centroid satisfies `side`.
const CutPiece& piece_where(const CutResult& r, const std::function<bool(const Vector3d&)>& side) {
  for (const CutPiece& p : r.pieces)
    if (side(centroid(r.refined, p.faces.front()))) return p;
  ADD_FAILURE() << "no piece on that side";
  return r.pieces.front();
}

const Vector3d kZ(0, 0, 1), kX(1, 0, 0);

TEST(CutAlongCurves, AClosedCurveCutsASphereInTwoPiecesWithTheAreasOnEachSideOfIt) {
  const TriMesh m = icosphere(3);
  const CutResult r = cut_along_curves(m, {m.num_vertices(), {plane_section(m, kZ, 0.3)}}, "c.json");
  ASSERT_EQ(r.pieces.size(), 2u);
  EXPECT_EQ(r.snapped, 0);
  const double whole = total_area(m);
  EXPECT_NEAR(area(r.refined, r.pieces[0].faces) + area(r.refined, r.pieces[1].faces), whole, 1e-12 * whole);
  // Each piece is exactly the part of the sphere mesh on its side of the plane.
  const CutPiece& cap = piece_where(r, [](const Vector3d& x) { return x.z() > 0.3; });
  const CutPiece& rest = piece_where(r, [](const Vector3d& x) { return x.z() < 0.3; });
  EXPECT_NEAR(area(r.refined, cap.faces), clipped_area(m, {{kZ, 0.3}}), 1e-12 * whole);
  EXPECT_NEAR(area(r.refined, rest.faces), clipped_area(m, {{-kZ, -0.3}}), 1e-12 * whole);
  for (int f : cap.faces) EXPECT_GT(centroid(r.refined, f).z(), 0.3);
  // Both are bounded by every segment of the curve.
  const size_t segments = r.curve_vertices[0].size();
  EXPECT_EQ(cap.bounds.size(), segments);
  EXPECT_EQ(rest.bounds.size(), segments);
  // The split mesh is two discs: two boundary loops, Euler characteristic 2 (1 + 1).
  EXPECT_EQ(boundary_loops(r.mesh).size(), 2u);
  EXPECT_EQ(euler_characteristic(r.mesh), 2);
}

// The closed curve through the middles of the edges at vertex v of a closed manifold mesh, in the
// order of the faces around v (consecutive middles share the face between their edges).
SurfaceCurve star_middles(const TriMesh& m, int v, std::vector<int>& star) {
  std::map<int, int> next;  // around v: for each face (v, a, b), a -> b
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == v) {
        next[m.F(f, (k + 1) % 3)] = m.F(f, (k + 2) % 3);
        star.push_back(f);
      }
  SurfaceCurve c{"star", true, {}};
  const int first = next.begin()->first;
  int w = first;
  do {
    c.points.push_back(SurfacePoint::on_edge(v, w, 0.5));
    w = next.at(w);
  } while (w != first && c.points.size() <= next.size());
  return c;
}

TEST(CutAlongCurves, LoopsAroundVerticesOfARealClosedMeshCutOutAQuarterOfEachStar) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const TriMesh m = read_mesh(dir + "/elephant.off");
  SurfaceCurveSet set{m.num_vertices(), {}};
  std::vector<std::vector<int>> stars;
  for (int v : {0, 700, 1400, 2100}) set.curves.push_back(star_middles(m, v, stars.emplace_back()));
  const CutResult r = cut_along_curves(m, set, "elephant-curves.json");
  ASSERT_EQ(r.pieces.size(), 5u);  // four small discs and the rest
  const double whole = total_area(m);
  double sum = 0;
  for (const CutPiece& p : r.pieces) sum += area(r.refined, p.faces);
  EXPECT_NEAR(sum, whole, 1e-12 * whole);
  for (size_t k = 0; k < stars.size(); ++k) {
    // The piece holding the star's centre: the triangles (v, middle, middle), a quarter of each face.
    const int v = std::vector<int>{0, 700, 1400, 2100}[k];
    const auto it = std::find_if(r.pieces.begin(), r.pieces.end(), [&](const CutPiece& p) {
      for (int f : p.faces)
        for (int c = 0; c < 3; ++c)
          if (r.refined.F(f, c) == v) return true;
      return false;
    });
    ASSERT_NE(it, r.pieces.end());
    EXPECT_EQ(it->faces.size(), stars[k].size());
    EXPECT_NEAR(area(r.refined, it->faces), area(m, stars[k]) / 4, 1e-12 * whole) << "vertex " << v;
    EXPECT_EQ(it->bounds.size(), set.curves[k].points.size());
  }
}

TEST(CutAlongCurves, EveryInsertedVertexLiesOnItsCurveAndMapsBackToTheInput) {
  const TriMesh m = icosphere(3);
  const CutResult r = cut_along_curves(m, {m.num_vertices(), {plane_section(m, kZ, 0.3)}}, "c.json");
  ASSERT_GT(r.refined.num_vertices(), m.num_vertices());
  ASSERT_EQ(r.origin.size(), static_cast<size_t>(r.refined.num_vertices()));
  EXPECT_TRUE(r.refined.V.topRows(m.num_vertices()).isApprox(m.V));
  for (int v = m.num_vertices(); v < r.refined.num_vertices(); ++v) {
    EXPECT_NEAR(r.refined.V(v, 2), 0.3, 1e-12) << "vertex " << v;
    EXPECT_LT((position(m, r.origin[static_cast<size_t>(v)]) - r.refined.V.row(v).transpose()).norm(), 1e-14);
  }
  // The refined faces keep the orientation of the input face they subdivide and none is degenerate.
  for (int f = 0; f < r.refined.num_faces(); ++f) {
    const Vector3d a = r.refined.V.row(r.refined.F(f, 0)).transpose(), b = r.refined.V.row(r.refined.F(f, 1)).transpose(),
                   c = r.refined.V.row(r.refined.F(f, 2)).transpose();
    EXPECT_GT((b - a).cross(c - a).dot(centroid(r.refined, f)), 0) << "face " << f;
  }
  // The copies of the split mesh are at their refined vertex's place.
  ASSERT_EQ(r.refined_vertex.size(), static_cast<size_t>(r.mesh.num_vertices()));
  for (int v = 0; v < r.mesh.num_vertices(); ++v)
    EXPECT_EQ(r.mesh.V.row(v), r.refined.V.row(r.refined_vertex[static_cast<size_t>(v)]));
}

// The seam edges of segment `ref`: a chain from its first to its last vertex along the segment.
void expect_segment_is_a_seam_chain(const CutResult& r, const TriMesh& m, const SurfaceCurve& c, CurveSegmentRef ref) {
  const std::vector<int>& cv = r.curve_vertices[static_cast<size_t>(ref.curve)];
  const int a = cv[static_cast<size_t>(ref.segment)], b = cv[(static_cast<size_t>(ref.segment) + 1) % cv.size()];
  const Vector3d pa = position(m, c.points[static_cast<size_t>(ref.segment)]),
                 pb = position(m, c.points[(static_cast<size_t>(ref.segment) + 1) % c.points.size()]);
  std::map<int, int> degree;
  double length = 0;
  for (const SeamEdge& s : r.seams) {
    if (!(s.on == ref)) continue;
    ++degree[s.v0];
    ++degree[s.v1];
    const Vector3d x0 = r.refined.V.row(s.v0).transpose(), x1 = r.refined.V.row(s.v1).transpose();
    length += (x1 - x0).norm();
    for (const Vector3d& x : {x0, x1}) EXPECT_LT((x - pa).cross(pb - pa).norm() / (pb - pa).norm(), 1e-12);
  }
  EXPECT_NEAR(length, (pb - pa).norm(), 1e-12) << "curve " << ref.curve << " segment " << ref.segment;
  for (const auto& [v, d] : degree) EXPECT_EQ(d, v == a || v == b ? 1 : 2) << "vertex " << v;
  EXPECT_EQ(degree.count(a) + degree.count(b), 2u);
}

TEST(CutAlongCurves, EveryCurveSegmentBecomesAChainOfSeamEdgesOnIt) {
  const TriMesh m = icosphere(3);
  const SurfaceCurve c = plane_section(m, kZ, 0.3);
  const CutResult r = cut_along_curves(m, {m.num_vertices(), {c}}, "c.json");
  for (int i = 0; i < static_cast<int>(c.points.size()); ++i) expect_segment_is_a_seam_chain(r, m, c, {0, i});
  // Each seam edge is an edge of the refined mesh and becomes two boundary edges of the split mesh.
  const EdgeTopology topo = edge_topology(r.refined);
  int boundary = 0;
  const EdgeTopology split = edge_topology(r.mesh);
  for (int e = 0; e < split.num_edges(); ++e) boundary += split.valence(e) == 1;
  EXPECT_EQ(boundary, 2 * static_cast<int>(r.seams.size()));
  for (const SeamEdge& s : r.seams) {
    bool found = false;
    for (int e = 0; e < topo.num_edges() && !found; ++e) found = topo.E(e, 0) == s.v0 && topo.E(e, 1) == s.v1;
    EXPECT_TRUE(found) << s.v0 << "-" << s.v1;
  }
}

TEST(CutAlongCurves, ACurveThroughVerticesAndAlongEdgesUsesThemAndAddsNoVertex) {
  // The equator of the subdivided octahedron runs through vertices and along edges.
  const TriMesh m = icosphere(2);
  const SurfaceCurve equator = plane_section(m, kZ, 0);
  for (const SurfacePoint& p : equator.points) ASSERT_EQ(p.kind, SurfacePoint::Kind::Vertex);
  const CutResult r = cut_along_curves(m, {m.num_vertices(), {equator}}, "c.json");
  EXPECT_EQ(r.refined.num_vertices(), m.num_vertices());
  EXPECT_EQ(r.refined.F, m.F);
  ASSERT_EQ(r.pieces.size(), 2u);
  EXPECT_EQ(r.seams.size(), equator.points.size());
  const double whole = total_area(m);
  EXPECT_NEAR(area(r.refined, r.pieces[0].faces), whole / 2, 1e-12 * whole);
  // The split mesh has every equator vertex twice.
  EXPECT_EQ(r.mesh.num_vertices(), m.num_vertices() + static_cast<int>(equator.points.size()));

  // On a flat grid: a vertex path found by shortest paths across the square (x = 0.5, along edges),
  // then a face point, a vertex and an edge point in one curve.
  const TriMesh g = test::grid_disc(4);
  const MeshGraph graph = mesh_graph(g);
  const std::vector<int> path = shortest_edge_path(graph, 2, 22);  // (0.5, 0) to (0.5, 1)
  SurfaceCurve line{"x=0.5", false, {}};
  for (int v : path) line.points.push_back(SurfacePoint::at_vertex(v));
  const CutResult s = cut_along_curves(g, {g.num_vertices(), {line}}, "c.json");
  EXPECT_EQ(s.refined.num_vertices(), g.num_vertices());
  ASSERT_EQ(s.pieces.size(), 2u);
  EXPECT_NEAR(area(s.refined, s.pieces[0].faces), 0.5, 1e-14);
  for (int i = 0; i + 1 < static_cast<int>(line.points.size()); ++i) expect_segment_is_a_seam_chain(s, g, line, {0, i});

  // Inside face 0 -> its corner (0.25, 0.25) (vertex 6) -> the middle of the edge from it to (0.5, 0.25).
  SurfaceCurve mixed{"", false,
                     {SurfacePoint::in_face(0, Vector3d(0.5, 0.3, 0.2)), SurfacePoint::at_vertex(6),
                      SurfacePoint::on_edge(6, 7, 0.5)}};
  const CutResult t = cut_along_curves(g, {g.num_vertices(), {mixed}}, "c.json");
  EXPECT_EQ(t.refined.num_vertices(), g.num_vertices() + 2);  // the face point and the edge point
  EXPECT_EQ(t.pieces.size(), 1u);                              // a slit inside the square
  for (int i = 0; i < 2; ++i) expect_segment_is_a_seam_chain(t, g, mixed, {0, i});
}

TEST(CutAlongCurves, CrossingCurvesMeetAtASharedVertexAndGiveFourPieces) {
  const TriMesh m = icosphere(3);
  const SurfaceCurve a = plane_section(m, kZ, 0.3), b = plane_section(m, kX, 0.17);
  const CutResult r = cut_along_curves(m, {m.num_vertices(), {a, b}}, "c.json");
  ASSERT_EQ(r.pieces.size(), 4u);
  EXPECT_EQ(r.snapped, 0);
  const double whole = total_area(m);
  for (const double sz : {1.0, -1.0})
    for (const double sx : {1.0, -1.0}) {
      const CutPiece& p = piece_where(r, [&](const Vector3d& x) { return sz * (x.z() - 0.3) > 0 && sx * (x.x() - 0.17) > 0; });
      EXPECT_NEAR(area(r.refined, p.faces), clipped_area(m, {{sz * kZ, sz * 0.3}, {sx * kX, sx * 0.17}}), 1e-12 * whole);
      // A quarter is bounded by both curves.
      EXPECT_TRUE(std::any_of(p.bounds.begin(), p.bounds.end(), [](const CurveSegmentRef& s) { return s.curve == 0; }));
      EXPECT_TRUE(std::any_of(p.bounds.begin(), p.bounds.end(), [](const CurveSegmentRef& s) { return s.curve == 1; }));
    }
  // The curves meet at two vertices, seam ends of both, on both planes.
  std::map<int, int> curves_at;
  for (const SeamEdge& s : r.seams)
    for (int v : {s.v0, s.v1}) curves_at[v] |= 1 << s.on.curve;
  int shared = 0;
  for (const auto& [v, bits] : curves_at)
    if (bits == 3) {
      ++shared;
      EXPECT_NEAR(r.refined.V(v, 2), 0.3, 1e-12);
      EXPECT_NEAR(r.refined.V(v, 0), 0.17, 1e-12);
    }
  EXPECT_EQ(shared, 2);
  for (int i = 0; i < static_cast<int>(a.points.size()); ++i) expect_segment_is_a_seam_chain(r, m, a, {0, i});
  for (int i = 0; i < static_cast<int>(b.points.size()); ++i) expect_segment_is_a_seam_chain(r, m, b, {1, i});

  // On the flat square: the line x = 0.5 along edges, crossed by a line through faces.
  const TriMesh g = test::grid_disc(4);
  SurfaceCurve along{"", false, {}};
  for (int j = 0; j <= 4; ++j) along.points.push_back(SurfacePoint::at_vertex(j * 5 + 2));
  SurfaceCurve across = straight_curve(g, {0.01, 0.302}, {0.99, 0.498});  // y = 0.3 + 0.2 x
  across.points.front() = SurfacePoint::on_edge(5, 10, 0.2);  // from the left side (0, 0.3) ...
  across.points.back() = SurfacePoint::at_vertex(14);         // ... to the right side's vertex (1, 0.5)
  const CutResult s = cut_along_curves(g, {g.num_vertices(), {along, across}}, "c.json");
  ASSERT_EQ(s.pieces.size(), 4u);
  // Below the crossing line y = 0.3 + 0.2 x: left of x = 0.5 the area is 0.5 * (0.3 + 0.4) / 2.
  const CutPiece& low_left = piece_where(s, [](const Vector3d& x) { return x.x() < 0.5 && x.y() < 0.3 + 0.2 * x.x(); });
  EXPECT_NEAR(area(s.refined, low_left.faces), 0.175, 1e-12);
  const CutPiece& low_right = piece_where(s, [](const Vector3d& x) { return x.x() > 0.5 && x.y() < 0.3 + 0.2 * x.x(); });
  EXPECT_NEAR(area(s.refined, low_right.faces), 0.225, 1e-12);
}

TEST(CutAlongCurves, AnOpenCurveEndingInsideCutsASlitAndOneFromSideToSideSeparates) {
  const TriMesh g = test::grid_disc(6);
  const SurfaceCurve slit = straight_curve(g, {0.23, 0.31}, {0.71, 0.58});
  const CutResult r = cut_along_curves(g, {g.num_vertices(), {slit}}, "c.json");
  ASSERT_EQ(r.pieces.size(), 1u);
  EXPECT_NEAR(area(r.refined, r.pieces[0].faces), 1.0, 1e-13);
  // Every slit vertex but its two ends is doubled; the square becomes an annulus (chi 0) whose inner
  // boundary runs along the slit and back.
  const int k = static_cast<int>(slit.points.size());
  EXPECT_EQ(r.mesh.num_vertices(), r.refined.num_vertices() + k - 2);
  EXPECT_EQ(euler_characteristic(r.mesh), 0);
  const auto loops = boundary_loops(r.mesh);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(std::min(loops[0].size(), loops[1].size()), static_cast<size_t>(2 * (k - 1)));

  // From (0, 0.3) on the left side to (1, 0.4) on the right side, across the faces between.
  SurfaceCurve side_to_side = straight_curve(g, {0.01, 0.301}, {0.99, 0.399});
  side_to_side.points.front() = SurfacePoint::on_edge(7, 14, 0.3 * 6 - 1);
  side_to_side.points.back() = SurfacePoint::on_edge(20, 27, 0.4 * 6 - 2);
  const CutResult s = cut_along_curves(g, {g.num_vertices(), {side_to_side}}, "c.json");
  ASSERT_EQ(s.pieces.size(), 2u);
  const CutPiece& low = piece_where(s, [](const Vector3d& x) { return x.y() < 0.3 + 0.1 * x.x(); });
  EXPECT_NEAR(area(s.refined, low.faces), 0.35, 1e-12);  // the integral of 0.3 + 0.1 x over [0, 1]
}

TEST(CutAlongCurves, PointsAndCrossingsWithinTheSnapThresholdOfAVertexGoToIt) {
  const TriMesh g = test::grid_disc(2);  // edges of 0.5; vertex 4 at (0.5, 0.5)
  // An edge point 0.002 from vertex 4 (under 0.01 x 0.5), then a face's corner.
  SurfaceCurve c{"", false, {SurfacePoint::on_edge(1, 4, 0.996), SurfacePoint::at_vertex(5)}};
  const CutResult r = cut_along_curves(g, {g.num_vertices(), {c}}, "c.json");
  EXPECT_EQ(r.curve_vertices[0][0], 4);
  EXPECT_GE(r.snapped, 1);
  // A curve point on another edge 0.002 from vertex 4.
  SurfaceCurve near{"", false, {SurfacePoint::on_edge(1, 4, 0.5), SurfacePoint::on_edge(4, 5, 0.004)}};
  const CutResult s = cut_along_curves(g, {g.num_vertices(), {near}}, "c.json");
  EXPECT_EQ(s.curve_vertices[0][1], 4);
  // Without snapping the same point is a new vertex 0.002 from vertex 4.
  const CutResult t = cut_along_curves(g, {g.num_vertices(), {c}}, "c.json", {.snap = 0});
  EXPECT_EQ(t.curve_vertices[0][0], g.num_vertices());
  EXPECT_EQ(t.snapped, 0);
  // The plane x = 0.2 passes within 1% of an edge of vertices of the sphere mesh: those crossings go
  // to the vertices, so no new vertex is that close to an input vertex, and the curve moves by at
  // most that much.
  const TriMesh m = icosphere(3);
  const CutResult u = cut_along_curves(m, {m.num_vertices(), {plane_section(m, kZ, 0.3), plane_section(m, kX, 0.2)}}, "c.json");
  EXPECT_GT(u.snapped, 0);
  ASSERT_EQ(u.pieces.size(), 4u);
  const EdgeTopology input = edge_topology(m);
  double shortest = INFINITY, longest = 0;
  for (int e = 0; e < input.num_edges(); ++e) {
    const double l = (m.V.row(input.E(e, 0)) - m.V.row(input.E(e, 1))).norm();
    shortest = std::min(shortest, l);
    longest = std::max(longest, l);
  }
  for (int v = m.num_vertices(); v < u.refined.num_vertices(); ++v)
    for (int w = 0; w < m.num_vertices(); ++w) EXPECT_GE((u.refined.V.row(v) - m.V.row(w)).norm(), 0.01 * shortest);
  for (const SeamEdge& e : u.seams)
    for (int v : {e.v0, e.v1}) {
      const double off = e.on.curve == 0 ? u.refined.V(v, 2) - 0.3 : u.refined.V(v, 0) - 0.2;
      EXPECT_LE(std::abs(off), 0.01 * longest) << "vertex " << v;
    }
  const double whole = total_area(m);
  double sum = 0;
  for (const CutPiece& p : u.pieces) sum += area(u.refined, p.faces);
  EXPECT_NEAR(sum, whole, 1e-12 * whole);
}

TEST(CutAlongCurves, RefusesCurvesOfAnotherMeshAndFacesOfZeroArea) {
  using test::thrown_message;
  const TriMesh g = test::grid_disc(2);
  SurfaceCurve c{"", false, {SurfacePoint::at_vertex(0), SurfacePoint::at_vertex(4)}};
  EXPECT_EQ(thrown_message<InvalidInput>([&] { cut_along_curves(g, {10, {c}}, "c.json"); }),
            "c.json: the curves were drawn on a mesh of 10 vertices, this mesh has 9");
  TriMesh flat;
  flat.V.resize(4, 3);
  flat.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0;
  flat.F.resize(2, 3);
  flat.F << 0, 1, 2, 0, 2, 3;  // face 0 lies on a line
  SurfaceCurve in_flat{"seam", false, {SurfacePoint::in_face(0, Vector3d(0.2, 0.3, 0.5)), SurfacePoint::at_vertex(1)}};
  EXPECT_EQ(thrown_message<InvalidInput>([&] { cut_along_curves(flat, {4, {in_flat}}, "c.json"); }),
            "c.json: curve 0 (seam) point 0: face 0 has zero area: a curve cannot pass inside it");
  EXPECT_EQ(thrown_message<InvalidInput>([&] { cut_along_curves(flat, {4, {c}}, "c.json", {.snap = 0.5}); }),
            "c.json: snap 0.500000 is outside [0, 0.25]");
}

}  // namespace
}  // namespace unfurl
