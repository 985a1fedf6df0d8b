#include "render/gl_name.h"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

#include "gl_fixture.h"
#include "render/framebuffer.h"
#include "render/mesh_buffers.h"
#include "render/scene.h"
#include "test_meshes.h"

namespace unfurl::render {
namespace {

static_assert(!std::is_copy_constructible_v<GlBuffer> && std::is_nothrow_move_constructible_v<GlBuffer>);

TEST(GlName, DeletesItsNameOnceWhenDestroyedOrReplaced) {
  test::GlTestContext gl(8, 8);
  GLuint name = 0;
  {
    GlBuffer a = GlBuffer::create();
    name = a.get();
    ASSERT_NE(name, 0u);
    glBindBuffer(GL_ARRAY_BUFFER, name);  // a buffer name is an object once bound
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_TRUE(glIsBuffer(name));
    GlBuffer b = std::move(a);
    EXPECT_EQ(a.get(), 0u);  // NOLINT(bugprone-use-after-move): a moved-from handle holds 0
    EXPECT_EQ(b.get(), name);
    EXPECT_TRUE(glIsBuffer(name));  // the move deleted nothing
  }
  EXPECT_FALSE(glIsBuffer(name));
  GlTexture t = GlTexture::create();
  const GLuint first = t.get();
  glBindTexture(GL_TEXTURE_2D, first);
  glBindTexture(GL_TEXTURE_2D, 0);
  t = GlTexture::create();  // replacing deletes the old name
  EXPECT_FALSE(glIsTexture(first));
  EXPECT_NE(t.get(), 0u);
}

TEST(GlName, MovedGlObjectsStillDraw) {
  test::GlTestContext gl(64, 64, 0);
  std::vector<MeshBuffers> meshes;
  for (int i = 0; i < 4; ++i) meshes.emplace_back(test::make_plane(100, 100, 2, 2));  // reallocates: moves
  MeshBuffers last = std::move(meshes.back());
  meshes.pop_back();
  Scene s;
  s.flat = {PlacedMesh{&last}};
  s.camera.target = {50, 50, 0};
  s.camera.yaw = -1.5707963267948966;
  s.camera.pitch = 1.5707963267948966;
  s.camera.distance = 100 / (2.0 * std::tan(0.5 * s.camera.fov_y));
  s.camera.scene_radius = 150;
  s.background = {0, 0, 1};
  EXPECT_NE(render_to_image(gl.context, gl.renderer, s).at(32, 32), (Rgba8{0, 0, 255, 255}));
  Framebuffer fb(8, 8, 0);
  const GLuint id = fb.id();
  Framebuffer moved = std::move(fb);
  EXPECT_EQ(moved.id(), id);
  EXPECT_TRUE(glIsFramebuffer(id));
}

}  // namespace
}  // namespace unfurl::render
