#include "render/shader_program.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "gl_fixture.h"
#include "render/shader_sources.h"

namespace unfurl::render {
namespace {

const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 a_position;
out vec3 v_color;
void main() { v_color = a_position; gl_Position = vec4(a_position, 1.0); }
)";

TEST(ShaderProgram, CompileErrorNamesTheFileAndCarriesTheGlslLog) {
  OsmesaContext context(8, 8);
  const char* frag =
      "#version 330 core\nin vec3 v_color;\nout vec4 o_color;\nvoid main() { o_color = vec4(undefined_thing, 1.0); }\n";
  try {
    ShaderProgram program({{"broken.vert", kVert}, {"broken.frag", frag}});
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("shaders/broken.frag"), std::string::npos) << what;
    EXPECT_NE(what.find("GLSL compile failed"), std::string::npos) << what;
    EXPECT_NE(what.find("undefined_thing"), std::string::npos) << what;  // from Mesa's info log
    EXPECT_NE(what.find("0:4"), std::string::npos) << what;              // the line of the error
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one-line message";
  }
}

TEST(ShaderProgram, LinkErrorNamesAllFiles) {
  OsmesaContext context(8, 8);
  // Each stage compiles, but u_scale is a float in one and a vec3 in the other: a link error.
  const char* vert = "#version 330 core\nuniform float u_scale;\nvoid main() { gl_Position = vec4(u_scale); }\n";
  const char* frag =
      "#version 330 core\nuniform vec3 u_scale;\nout vec4 o_color;\nvoid main() { o_color = vec4(u_scale, 1.0); }\n";
  try {
    ShaderProgram program({{"a.vert", vert}, {"b.frag", frag}});
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("a.vert+b.frag"), std::string::npos) << what;
    EXPECT_NE(what.find("GLSL link failed"), std::string::npos) << what;
    EXPECT_NE(what.find("u_scale"), std::string::npos) << what;
  }
}

TEST(ShaderProgram, UnknownStageExtensionIsInvalidInput) {
  OsmesaContext context(8, 8);
  EXPECT_THROW(ShaderProgram(std::vector<ShaderSource>{{"shader.glsl", kVert}}), InvalidInput);
}

TEST(EmbeddedShaders, EveryShaderFileIsEmbeddedAndTheProgramsLink) {
  const auto names = embedded_shader_names();
  for (const char* n :
       {"mesh.vert", "mesh.frag", "line.vert", "line.geom", "line.frag", "overlay.vert", "overlay.frag"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_EQ(embedded_shader(n).rfind("#version 330 core", 0), 0u) << n;
  }
  OsmesaContext context(8, 8);
  EXPECT_NO_THROW(Renderer renderer);
}

TEST(EmbeddedShaders, UnknownNameThrowsNamingIt) {
  try {
    embedded_shader("nope.frag");
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("shaders/nope.frag"), std::string::npos) << e.what();
  }
}

TEST(OsmesaContext, GivesACoreProfileOfAtLeast33AndRejectsBadSizes) {
  OsmesaContext context(16, 8);
  GLint major = 0, minor = 0, mask = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_GE(major * 10 + minor, 33);
  EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(gl_info().renderer.empty());
  EXPECT_EQ(context.read_pixels().width, 16);
  EXPECT_THROW(OsmesaContext(0, 10), InvalidInput);
  EXPECT_THROW(OsmesaContext(10, 5000), InvalidInput);
}

TEST(OsmesaContext, ReadPixelsIsTopRowFirst) {
  OsmesaContext context(4, 4);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 3, 4, 1);  // GL row 3 = the top row
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image image = context.read_pixels();
  EXPECT_EQ(image.at(0, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(image.at(0, 3), (Rgba8{0, 0, 255, 255}));
}

}  // namespace
}  // namespace unfurl::render
