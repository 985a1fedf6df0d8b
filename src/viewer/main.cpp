// unfurl-viewer: flattens a built-in surface or a mesh piece by piece and shows it, Catmull's
// parameter-space checkerboard next to the flattening. See viewer_usage() (viewer_options.cpp).
#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

#include "app_state.h"
#include "cli/parse/version.h"
#include "core/io/mesh_file.h"
#include "core/flatten/registry.h"
#include "curve_actions.h"
#include "curve_script.h"
#include "export.h"
#include "formula_box.h"
#include "glfw_context.h"
#include "input.h"
#include "keep_libraries_loaded.h"
#include "layout.h"
#include "panels/panels.h"
#include "pattern_view.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "viewer_options.h"

namespace {

using namespace unfurl;

void configure(viewer::AppState& state, const viewer::ViewerOptions& opt) {
  state.use_mesh = !opt.mesh_path.empty();
  state.mesh_path = opt.mesh_path;
  state.mesh_units = opt.units.value_or(default_length_unit(opt.mesh_path));
  if (opt.nu > 0 && opt.nv > 0) state.cad_grid = {opt.nu, opt.nv};
  state.join_faces = opt.join_faces;
  state.surface = viewer::SurfaceSpec{opt.surface, opt.params, opt.nu, opt.nv, opt.formula, opt.domain};
  state.use_formula = !opt.formula.empty();
  state.formula_text = state.use_formula ? opt.formula : viewer::kDefaultFormula;
  if (state.use_formula)  // the panel's parameter widgets (the options checked the formula already)
    state.formula_params =
        std::static_pointer_cast<const FormulaSurface>(viewer::make_spec_surface(state.surface))->params();
  state.method = !opt.method.empty() ? opt.method : viewer::default_method(opt);
  state.options = opt.options;
  // The piece options (--threshold-left/-right, --auto-rule) live in the viewer's piece list.
  state.pieces.auto_grow = opt.options.pieces.grow;
  state.pieces.rule = opt.options.pieces.rule;
  if (opt.threshold) state.pieces.auto_grow = GrowOptions{*opt.threshold, *opt.threshold};
  for (const InitialCurve& c : opt.picks) viewer::add_piece(state.pieces, c, state.pieces.auto_grow);
  for (const MeshCurve& c : opt.mesh_picks) viewer::add_piece(state.pieces, c, state.pieces.auto_grow);
  if (!opt.mesh_picks.empty()) state.selected_piece = static_cast<int>(state.pieces.specs.size()) - 1;
  state.isoline_field = opt.isolines;
  state.isoline_levels = opt.isoline_levels;
  state.pieces.auto_cover = opt.auto_cover;
  viewer::configure_curve_tool(state, opt);
  state.scene.mode = opt.view;
  state.pattern_settings = opt.pattern;
  if (opt.heat) state.heat_field = *opt.heat;
  state.scene.pattern_heat = opt.heat && opt.view == render::ViewMode::pattern;  // the field on the flat pieces
}

// --texture KIND or an image file (throws IoError naming a file that cannot be read) and --square.
void apply_texture_option(viewer::AppState& state, const viewer::ViewerOptions& opt) {
  using render::TextureKind;
  state.fixed_square = opt.square;
  const std::pair<const char*, TextureKind> kinds[] = {{"plain", TextureKind::plain},
                                                       {"checker", TextureKind::checker},
                                                       {"stripes", TextureKind::stripes},
                                                       {"grid", TextureKind::grid}};
  if (opt.texture.empty()) return;
  for (const auto& [name, kind] : kinds) {
    if (opt.texture == name) {
      state.scene.texture.kind = kind;
      return;
    }
  }
  state.image.emplace(render::ImageTexture::load(opt.texture));
  state.image_path = opt.texture;
  state.scene.texture.kind = TextureKind::image;
}

// The monitor's content scale (1 on an ordinary screen, e.g. 2 on a high-DPI one).
float content_scale(GLFWwindow* window) {
  float xs = 1.0f, ys = 1.0f;
  glfwGetWindowContentScale(window, &xs, &ys);
  return std::max({xs, ys, 1.0f});
}

// High-DPI: ImGui sizes and fonts follow the monitor's content scale (the framebuffer may also be
// larger than the window; rendering uses the framebuffer size, input the window size).
void scale_ui(GLFWwindow* window) {
  const float s = content_scale(window);
  if (s > 1.0f) {
    ImGui::GetStyle().ScaleAllSizes(s);
    ImGui::GetIO().FontGlobalScale = s;
  }
}

int run(const viewer::ViewerOptions& opt) {
  viewer::GlfwContext context(opt.width, opt.height, "Unfurl viewer");
  // Sanitizer builds only (see keep_libraries_loaded.h): libGL and the Mesa driver are loaded now,
  // so an error before the loop (a missing --texture image) exits with them resident too.
  viewer::keep_libraries_loaded();
  glfwSwapInterval(opt.frames > 0 ? 0 : 1);
  const bool scripted = opt.frames > 0;
  int exit_code = 0;
  {
    viewer::AppState state;
    configure(state, opt);
    state.gl_renderer = render::gl_info().renderer;
    render::Renderer renderer(render::RendererOptions{opt.msaa});
    state.msaa_samples = renderer.msaa_samples();
    apply_texture_option(state, opt);
    state.gltf_layout = opt.gltf_layout;

    viewer::install_input_callbacks(context.window(), state);  // before ImGui, which chains to them
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the binary
    ImGui::StyleColorsLight();
    scale_ui(context.window());
    ImGui_ImplGlfw_InitForOpenGL(context.window(), true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    viewer::keep_libraries_loaded();  // again, for what ImGui's GL loader opened

    viewer::request_flatten(state);
    bool click_pending = !opt.clicks.empty();
    size_t next_click = 0;
    bool type_pending = !opt.type_formula.empty();
    bool reflatten_pending = opt.reflatten_threshold.has_value() || opt.reflatten_iterations.has_value();
    long long frames_with_result = 0;
    bool first_result = true;
    double last_time = glfwGetTime();
    while (!context.should_close()) {
      glfwPollEvents();
      if (!state.pending_drop.empty()) {
        viewer::open_mesh_file(state, state.pending_drop);
        state.pending_drop.clear();
      }
      const int w = context.width(), h = context.height();
      int win_w = 1, win_h = 1;
      glfwGetWindowSize(context.window(), &win_w, &win_h);
      state.layout = viewer::viewer_layout(win_w, win_h, w, h, content_scale(context.window()), !opt.hide_panels);
      const render::RenderTarget& target = state.layout.target;
      if (viewer::apply_worker_result(state, target.width, target.height)) {
        // The flattening the command line asked for by name: if the method failed or refused the
        // input (a projection would be shown in its place), say so and exit 1.
        const bool asked = first_result && !opt.method.empty();
        first_result = false;
        const bool refused = state.status == "failed" || (state.result && !state.result->warning.empty());
        if ((asked && refused) || (scripted && state.status == "failed")) {
          std::fprintf(stderr, "unfurl-viewer: %s\n", state.error.c_str());
          exit_code = 1;
          break;
        }
        if (scripted) {
          std::printf("result: %s; %s\n", state.status.c_str(), state.last_upload.c_str());
          // The red note of the status line, for scripts: one "problem:" line each.
          if (state.result)
            for (const Problem& p : state.result->problems) std::printf("problem: %s\n", p.text().c_str());
          if (state.result && !state.result->source->note.empty())
            std::printf("note: %s\n", state.result->source->note.c_str());
          std::fflush(stdout);  // scripts driving the window wait for this line
        }
      }
      if (click_pending && state.result && !state.worker.busy()) {
        // One scripted click per frame with a result; on a mesh file the clicked vertices make one
        // curve, picked after the last click (as Enter does).
        const std::array<double, 2> at = opt.clicks[next_click++];
        click_pending = next_click < opt.clicks.size();
        bool ok = true;
        if (state.curve_tool.active) {
          // The curve tool: each click adds a surface point; after the last, close, end or cut.
          if (!viewer::scripted_curve_click(state, at, !click_pending, opt)) {
            std::fprintf(stderr, "unfurl-viewer: --click %g,%g: %s\n", at[0], at[1], state.curve_tool.error.c_str());
            exit_code = 1;
            break;
          }
        } else if (state.use_mesh) {
          const std::optional<int> v = viewer::vertex_under(state, at[0], at[1], state.layout.scene);
          ok = v.has_value();
          if (v) {
            std::printf("clicked vertex %d\n", *v);
            if (!viewer::click_mesh_vertex(state, *v)) {
              std::fprintf(stderr, "unfurl-viewer: --click %g,%g: %s\n", at[0], at[1], state.error.c_str());
              exit_code = 1;
              break;
            }
            if (!click_pending && !state.draft.vertices.empty()) {
              const std::string curve = describe_mesh_curve(viewer::draft_mesh_curve(state.draft));
              if (!viewer::finish_draft(state)) {
                std::fprintf(stderr, "unfurl-viewer: --click: %s\n", state.error.c_str());
                exit_code = 1;
                break;
              }
              std::printf("picked %s\n", curve.c_str());
            }
          }
        } else {
          const std::optional<InitialCurve> c = viewer::curve_under(state, at[0], at[1], state.layout.scene);
          ok = c.has_value();
          if (c) {
            std::printf("picked %s\n", describe_curve(*c).c_str());
            viewer::pick_curve(state, *c);
          }
        }
        if (!ok) {
          std::fprintf(stderr, "unfurl-viewer: --click %g,%g: no %s under that point\n", at[0], at[1],
                       state.use_mesh ? "surface" : "isoparametric");
          exit_code = 1;
          break;
        }
        glfwSetCursorPos(context.window(), at[0], at[1]);  // keeps it highlighted
      }

      if (type_pending && state.result && !state.worker.busy()) {
        // Typed key by key: every prefix is compiled as the box compiles it, and each one that makes
        // a surface re-samples it (the worker drops a computation a newer request replaces).
        type_pending = false;
        int resampled = 0;
        for (size_t n = 1; n <= opt.type_formula.size(); ++n)
          resampled += viewer::apply_formula_text(state, opt.type_formula.substr(0, n)) ? 1 : 0;
        std::printf("typed %zu keys: %d re-sampled; formula %s\n", opt.type_formula.size(), resampled,
                    state.formula_error.empty() ? "ok" : ("error: " + state.formula_error).c_str());
        std::fflush(stdout);
      }

      if (reflatten_pending && !click_pending && state.result && !state.worker.busy()) {
        reflatten_pending = false;
        if (opt.reflatten_threshold && !state.pieces.specs.empty())
          state.pieces.specs[0].grow = GrowOptions{*opt.reflatten_threshold, *opt.reflatten_threshold};
        if (opt.reflatten_iterations) state.options.relax.max_iterations = *opt.reflatten_iterations;
        std::printf("first: %s; %s\n", state.status.c_str(), state.last_upload.c_str());
        viewer::request_flatten(state);
      }

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      viewer::handle_input(state, context.window());
      if (!opt.hide_panels) viewer::draw_sidebar(state);
      ImGui::Render();

      if (w > 0 && h > 0) {
        // The whole window first (under the sidebar), then the scene in its region.
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDisable(GL_SCISSOR_TEST);
        glViewport(0, 0, w, h);
        glClearColor(0.8f, 0.8f, 0.8f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (target.width > 0 && target.height > 0) {
          try {
            viewer::prepare_scene(state);
            if (state.scene.flat.empty()) throw InvalidInput("nothing loaded yet");
            render::render_scene(renderer, state.scene, target);
          } catch (const std::exception& e) {
            if (state.result) state.error = e.what();  // shown in the sidebar status line; keep running
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glDisable(GL_SCISSOR_TEST);
            glViewport(0, 0, w, h);
            glClearColor(0.8f, 0.8f, 0.8f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
          }
        }
        glViewport(0, 0, w, h);
      }
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      if (state.screenshot_requested) {
        state.screenshot_requested = false;
        try {
          viewer::save_screenshot(context.read_pixels(), state.screenshot_path);
          state.status = "wrote " + state.screenshot_path;
          if (state.screenshot_path == state.screenshot_suggestion)  // the next one gets a new name
            state.screenshot_path = state.screenshot_suggestion = viewer::next_free_path(state.screenshot_path);
        } catch (const std::exception& e) {
          state.error = e.what();
        }
      }
      ++state.stats.frames;
      const bool ready = state.result && !state.worker.busy() && !viewer::curve_smoothing_busy(state) && !click_pending &&
                         !reflatten_pending && !type_pending;
      if (ready) ++frames_with_result;
      const bool last = scripted && ready && frames_with_result >= opt.frames;
      if (last && !opt.screenshot.empty()) {
        try {
          viewer::save_screenshot(context.read_pixels(), opt.screenshot);
          std::printf("wrote %s (%dx%d)\n", opt.screenshot.c_str(), w, h);
          // The scene's rectangle in the screenshot (top-left origin), for the tests' checks.
          std::printf("scene region %d,%d %dx%d\n", target.x, h - target.y - target.height, target.width,
                      target.height);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "unfurl-viewer: %s\n", e.what());
          exit_code = 1;
        }
      }
      if (last && !opt.export_path.empty()) {
        try {
          viewer::export_flattening(state.result->flat, opt.export_path,
                                    viewer::shown_gltf_choice(state.scene.texture, state.image_path, state.gltf_layout));
          std::printf("wrote %s\n", opt.export_path.c_str());
        } catch (const std::exception& e) {
          std::fprintf(stderr, "unfurl-viewer: %s\n", e.what());
          exit_code = 1;
        }
      }
      if (last && !opt.pattern_path.empty()) {
        try {
          viewer::update_pattern(state);
          viewer::export_pattern(state, opt.pattern_path);
          const Pattern& p = *state.pattern.pattern;
          std::printf("wrote %s: %zu piece(s), %zu seam(s)\n", opt.pattern_path.c_str(), p.pieces.size(), p.seams.size());
          for (const std::string& line : viewer::seam_lines(state)) std::printf("  seam %s\n", line.c_str());
        } catch (const std::exception& e) {
          std::fprintf(stderr, "unfurl-viewer: %s\n", e.what());
          exit_code = 1;
        }
      }
      context.swap_buffers();
      const double now = glfwGetTime();
      state.stats.last_ms = 1000.0 * (now - last_time);
      state.stats.smoothed_ms =
          state.stats.frames == 1 ? state.stats.last_ms : 0.9 * state.stats.smoothed_ms + 0.1 * state.stats.last_ms;
      last_time = now;
      if (last) {
        std::printf("%s; %s\n", state.status.c_str(), state.last_upload.c_str());
        // What the overlays hold, for the tests' checks.
        if (!opt.save_curves.empty()) {
          if (!viewer::save_curves(state)) {
            std::fprintf(stderr, "unfurl-viewer: --save-curves: %s\n", state.curve_tool.error.c_str());
            exit_code = 1;
            break;
          }
          std::printf("%s\n", state.curve_tool.message.c_str());
        }
        if (!state.isoline_field.empty())
          std::printf("isolines of %s: %d levels, %d segments\n", state.isoline_field.c_str(), state.isoline_levels,
                      state.overlays.isoline_segments);
        if (state.overlays.parallels)
          std::printf("piece %d: initial curve %s, %d parallels, %d segments\n", state.selected_piece,
                      viewer::short_curve_text(describe_chart_curve(
                          state.result->flat.charts[static_cast<size_t>(state.selected_piece)].figures.initial_curve))
                          .c_str(),
                      state.overlays.parallel_levels, state.overlays.parallel_segments);
        break;
      }
    }
    if (scripted) {
      std::fputs(viewer::curve_tool_report(state).c_str(), stdout);  // the curves, for the tests' checks
      std::printf("final: %s; camera yaw %.3f pitch %.3f distance %.1f\n", state.status.c_str(), state.scene.camera.yaw,
                  state.scene.camera.pitch, state.scene.camera.distance);
      std::printf("%lld frames, %.2f ms per frame (smoothed), GL_RENDERER %s, msaa %d\n", state.stats.frames,
                  state.stats.smoothed_ms, state.gl_renderer.c_str(), state.msaa_samples);
      if (!opt.hide_panels) std::printf("sidebar overflow %.0f px\n", state.sidebar_overflow);
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    // state's worker (joined), GPU buffers and the renderer go before the context (end of this block).
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  unfurl::viewer::ViewerOptions opt;
  try {
    opt = unfurl::viewer::parse_viewer_options(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unfurl-viewer: %s\n", e.what());
    return 2;
  }
  if (opt.help) {
    std::fputs(unfurl::viewer::viewer_usage().c_str(), stdout);
    return 0;
  }
  if (opt.version) {
    std::printf("unfurl-viewer %s\n", unfurl::cli::kVersion);
    return 0;
  }
  try {
    return run(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unfurl-viewer: %s\n", e.what());
    return 1;
  }
}
