#include "render/texture.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "gl_fixture.h"
#include "golden.h"
#include "render/scene.h"
#include "test_meshes.h"

namespace unfurl::render {
namespace {

TEST(ImageTexture, MissingFileThrowsIoErrorNamingTheFile) {
  OsmesaContext context(8, 8);
  const std::string path = "/nonexistent/textures/leather_checker.png";
  try {
    ImageTexture::load(path);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ImageTexture, IsMipmappedWithAnisotropicFilteringWhereAvailable) {
  OsmesaContext context(8, 8);
  const ImageTexture tex(Image(64, 32, {10, 20, 30, 255}));
  EXPECT_EQ(tex.width(), 64);
  EXPECT_EQ(tex.height(), 32);
  glBindTexture(GL_TEXTURE_2D, tex.id());
  GLint min_filter = 0, levels_w = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min_filter);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 6, GL_TEXTURE_WIDTH, &levels_w);  // 64 -> 1 in 6 halvings
  EXPECT_EQ(min_filter, GL_LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(levels_w, 1);
  if (GLAD_GL_EXT_texture_filter_anisotropic || GLAD_GL_ARB_texture_filter_anisotropic) {
    GLfloat a = 0;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, &a);
    EXPECT_GT(a, 1.0f);
    EXPECT_FLOAT_EQ(a, tex.anisotropy());
  } else {
    EXPECT_FLOAT_EQ(tex.anisotropy(), 1.0f);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

// An image laid on a 100 mm square with square = 100 appears upright: its top row at high v.
// (Quadrants of 32 x 32 texels: llvmpipe's anisotropic filter widens the footprint by a texel or two
// even when magnifying, so single-texel quadrants would blur.)
TEST(ImageTexture, AppearsUprightThroughTheUvs) {
  test::GlTestContext gl(200, 200, 0);
  Image img(64, 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool right = x >= 32, bottom = y >= 32;
      img.set(x, y,
              bottom ? (right ? Rgba8{255, 255, 0, 255} : Rgba8{0, 0, 255, 255})
                     : (right ? Rgba8{0, 255, 0, 255} : Rgba8{255, 0, 0, 255}));
    }
  }
  const std::string path = test::test_output_dir("texture") + "/quadrants.png";
  write_png(img, path);
  const ImageTexture tex = ImageTexture::load(path);
  const MeshBuffers mesh(test::make_plane(100, 100, 1, 1));
  Scene s;
  s.mode = ViewMode::pattern;
  s.flat = {PlacedMesh{&mesh}};
  s.pattern_camera.center = {50, 50};
  s.pattern_camera.height = 100;
  s.pattern_outline = false;
  s.scale_bar = false;
  s.texture.kind = TextureKind::image;
  s.texture.image = &tex;
  s.texture.square = 100;
  const Image out = render_to_image(gl.context, gl.renderer, s);
  EXPECT_LE(test::rgb_distance(out.at(50, 50), {255, 0, 0, 255}), 3);
  EXPECT_LE(test::rgb_distance(out.at(150, 50), {0, 255, 0, 255}), 3);
  EXPECT_LE(test::rgb_distance(out.at(50, 150), {0, 0, 255, 255}), 3);
  EXPECT_LE(test::rgb_distance(out.at(150, 150), {255, 255, 0, 255}), 3);
}

}  // namespace
}  // namespace unfurl::render
