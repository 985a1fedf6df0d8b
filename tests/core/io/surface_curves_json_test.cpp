#include "core/io/surface_curves_json.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/io_test_helpers.h"

namespace unfurl {
namespace {

using test::thrown_message;

TEST(SurfaceCurvesJson, EveryPointKindRoundTripsThroughTheFileExactly) {
  SurfaceCurveSet set;
  set.vertex_count = 8412;
  set.curves.push_back({"heel seam", false,
                        {SurfacePoint::at_vertex(12), SurfacePoint::on_edge(12, 40, 0.1 + 0.2),
                         SurfacePoint::in_face(7, Eigen::Vector3d(0.2, 0.3, 0.5))}});
  set.curves.push_back({"", true, {SurfacePoint::at_vertex(1), SurfacePoint::at_vertex(2), SurfacePoint::at_vertex(3)}});
  const std::string path = test::scratch_dir("surface_curves_json") + "/roundtrip.json";
  write_surface_curves(path, set);
  const SurfaceCurveSet back = read_surface_curves(path);
  EXPECT_EQ(back.vertex_count, 8412);
  ASSERT_EQ(back.curves.size(), 2u);
  EXPECT_EQ(back.curves[0].name, "heel seam");
  EXPECT_FALSE(back.curves[0].closed);
  EXPECT_TRUE(back.curves[1].closed);
  ASSERT_EQ(back.curves[0].points.size(), 3u);
  const SurfacePoint& e = back.curves[0].points[1];
  EXPECT_EQ(e.kind, SurfacePoint::Kind::Edge);
  EXPECT_EQ(e.v0, 12);
  EXPECT_EQ(e.v1, 40);
  EXPECT_EQ(e.t, 0.1 + 0.2);  // bit-exact: the shortest round-trip form
  const SurfacePoint& f = back.curves[0].points[2];
  EXPECT_EQ(f.kind, SurfacePoint::Kind::Face);
  EXPECT_EQ(f.face, 7);
  EXPECT_EQ(f.bary, Eigen::Vector3d(0.2, 0.3, 0.5));
  EXPECT_EQ(surface_curves_text(back), surface_curves_text(set));
}

TEST(SurfaceCurvesJson, OptionalFieldsDefaultAndTheDocumentedExampleParses) {
  const SurfaceCurveSet s = parse_surface_curves(
      R"({"format": "unfurl-curves", "version": 1, "vertex_count": 3, "curves": [{"points": [{"vertex": 0}, {"edge": [1, 2], "t": 1}]}]})",
      "c.json");
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].name, "");
  EXPECT_FALSE(s.curves[0].closed);
  EXPECT_EQ(s.curves[0].points[1].t, 1.0);
}

TEST(SurfaceCurvesJson, MalformedFilesGiveOneLineNamingTheFileAndTheFault) {
  const auto msg = [](const std::string& body) {
    return thrown_message<InvalidInput>([&] {
      parse_surface_curves(R"({"format": "unfurl-curves", "version": 1, "vertex_count": 3, "curves": [)" + body + "]}", "c.json");
    });
  };
  EXPECT_EQ(msg(R"({"points": [{"vertex": -1}]})"), "c.json: curve 0 point 0: \"vertex\" must be an integer from 0 to 2147483647");
  EXPECT_EQ(msg(R"({"points": [{"vertex": 1.5}]})"), "c.json: curve 0 point 0: \"vertex\" must be an integer from 0 to 2147483647");
  EXPECT_EQ(msg(R"({"points": [{"edge": [1], "t": 0}]})"), "c.json: curve 0 point 0: \"edge\" must be a pair of vertex indices [A, B]");
  EXPECT_EQ(msg(R"({"points": [{"edge": [1, 2]}]})"),
            "c.json: curve 0 point 0: an edge point needs \"t\", its parameter from the first vertex (0) to the second (1)");
  EXPECT_EQ(msg(R"({"points": [{"edge": [1, 2], "t": "x"}]})"), "c.json: curve 0 point 0: \"t\" must be a number");
  EXPECT_EQ(msg(R"({"points": [{"face": 0}]})"), "c.json: curve 0 point 0: a face point needs \"bary\": three barycentric coordinates");
  EXPECT_EQ(msg(R"({"points": [{"vertex": 0, "t": 1}]})"), "c.json: curve 0 point 0: unknown key \"t\" (expected vertex)");
  EXPECT_EQ(msg(R"({"points": [{"nearest": 0}]})"), "c.json: curve 0 point 0: a point needs \"vertex\", \"edge\" or \"face\"");
  EXPECT_EQ(msg(R"({"pionts": []})"), "c.json: curve 0: unknown key \"pionts\" (expected closed, name, points)");
  EXPECT_EQ(msg(R"({"closed": 1, "points": []})"), "c.json: curve 0: \"closed\" must be true or false");
  EXPECT_EQ(thrown_message<InvalidInput>([] { parse_surface_curves(R"({"format": "unfurl-curves", "version": 2, "vertex_count": 3, "curves": []})", "c.json"); }),
            "c.json: \"version\" must be 1 (the only version this build reads)");
  EXPECT_EQ(thrown_message<InvalidInput>([] { parse_surface_curves(R"({"version": 1})", "c.json"); }),
            "c.json: \"format\" must be \"unfurl-curves\"");
  EXPECT_EQ(thrown_message<InvalidInput>([] { parse_surface_curves(R"([1, 2])", "c.json"); }),
            "c.json: a curves file is one JSON object with \"format\": \"unfurl-curves\"");
  const std::string bad = thrown_message<IoError>([] { parse_surface_curves("{\"format\": ", "c.json"); });
  EXPECT_EQ(bad.rfind("c.json: not JSON: ", 0), 0u) << bad;
  EXPECT_EQ(bad.find('\n'), std::string::npos);
  const std::string missing = thrown_message<IoError>([] { read_surface_curves("/nonexistent/c.json"); });
  EXPECT_EQ(missing.rfind("/nonexistent/c.json: ", 0), 0u) << missing;
}

}  // namespace
}  // namespace unfurl
