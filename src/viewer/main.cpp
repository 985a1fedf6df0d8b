// unfurl-viewer: shows a surface with Catmull's parameter-space checkerboard next to the flattened one.
//   unfurl-viewer [mesh.obj] [--view catmull|flat|split|pattern|heat] [--frames N] [--screenshot out.png]
//                 [--size WxH]
// Without a mesh it shows a built-in demo (a conical lampshade and its exact development).
#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "app_state.h"
#include "demo_mesh.h"
#include "glfw_context.h"
#include "input.h"
#include "keep_libraries_loaded.h"
#include "mesh_pair.h"
#include "panels/panels.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace {

struct Options {
  std::string mesh_path;
  std::string view = "split";
  std::string screenshot;
  int frames = 0;
  int width = 1280;
  int height = 800;
};

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: unfurl-viewer [mesh.obj] [--view catmull|flat|split|pattern|heat] [--frames N]\n"
               "                     [--screenshot out.png] [--size WxH]\n"
               "Without a mesh, shows the built-in demo. --frames N renders N frames and exits 0;\n"
               "--screenshot saves the last frame as PNG.\n");
}

bool parse_view(const std::string& name, unfurl::render::ViewMode& mode) {
  using unfurl::render::ViewMode;
  for (ViewMode m : {ViewMode::catmull, ViewMode::flat, ViewMode::split, ViewMode::pattern, ViewMode::heat}) {
    if (name == unfurl::render::view_mode_name(m)) {
      mode = m;
      return true;
    }
  }
  return false;
}

int run(const Options& opt) {
  using namespace unfurl;
  viewer::GlfwContext context(opt.width, opt.height, "Unfurl viewer");
  glfwSwapInterval(opt.frames > 0 ? 0 : 1);
  int exit_code = 0;
  {
    viewer::AppState state;
    state.max_frames = opt.frames;
    state.screenshot_path = opt.screenshot;
    state.gl_renderer = render::gl_info().renderer;
    if (!parse_view(opt.view, state.scene.mode)) {
      std::fprintf(stderr, "unknown view '%s'\n", opt.view.c_str());
      return 2;
    }
    state.meshes = opt.mesh_path.empty() ? viewer::make_demo_cone() : viewer::mesh_pair_from_obj(opt.mesh_path);
    render::Renderer renderer;
    const double aspect = static_cast<double>(context.width()) / std::max(context.height(), 1);
    viewer::upload_meshes(state, aspect);

    viewer::install_input_callbacks(context.window(), state);  // before ImGui, which chains to it
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the binary
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(context.window(), true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    viewer::keep_libraries_loaded();  // sanitizer builds only: see keep_libraries_loaded.h

    double last_time = glfwGetTime();
    while (!context.should_close()) {
      glfwPollEvents();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      viewer::handle_input(state, context.window());
      viewer::draw_view_panel(state);
      viewer::draw_stats_panel(state);
      ImGui::Render();

      const int w = context.width(), h = context.height();
      if (w > 0 && h > 0) {
        try {
          viewer::prepare_scene(state);
          render::render_scene(renderer, state.scene, render::RenderTarget{0, w, h});
        } catch (const std::exception& e) {
          state.error = e.what();  // shown in the stats panel; keep running
          glBindFramebuffer(GL_FRAMEBUFFER, 0);
          glViewport(0, 0, w, h);
          glClearColor(0.8f, 0.8f, 0.8f, 1.0f);
          glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        }
      }
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      ++state.stats.frames;
      const bool last = state.max_frames > 0 && state.stats.frames >= state.max_frames;
      if (last && !state.screenshot_path.empty()) {
        try {
          render::write_png(context.read_pixels(), state.screenshot_path);
          std::printf("wrote %s (%dx%d)\n", state.screenshot_path.c_str(), w, h);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s\n", e.what());
          exit_code = 1;
        }
      }
      context.swap_buffers();
      const double now = glfwGetTime();
      state.stats.last_ms = 1000.0 * (now - last_time);
      state.stats.smoothed_ms =
          state.stats.frames == 1 ? state.stats.last_ms : 0.9 * state.stats.smoothed_ms + 0.1 * state.stats.last_ms;
      last_time = now;
      if (last) break;
    }
    if (state.max_frames > 0) {
      std::printf("%lld frames, %.2f ms per frame (smoothed), GL_RENDERER %s\n", state.stats.frames,
                  state.stats.smoothed_ms, state.gl_renderer.c_str());
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    // state's GPU buffers and the renderer go before the context (end of this block).
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--frames") {
      opt.frames = std::atoi(value("--frames").c_str());
    } else if (a == "--screenshot") {
      opt.screenshot = value("--screenshot");
    } else if (a == "--view") {
      opt.view = value("--view");
    } else if (a == "--size") {
      const std::string s = value("--size");
      if (std::sscanf(s.c_str(), "%dx%d", &opt.width, &opt.height) != 2 || opt.width < 1 || opt.height < 1) {
        std::fprintf(stderr, "bad --size '%s' (expected WxH)\n", s.c_str());
        return 2;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      usage(stderr);
      return 2;
    } else {
      opt.mesh_path = a;
    }
  }
  try {
    return run(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unfurl-viewer: %s\n", e.what());
    return 1;
  }
}
