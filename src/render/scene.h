#pragma once
/// What to draw, as a plain value (Scene), and render_scene(), which draws it into the current
/// context. Views: `catmull` (the mesh with Catmull parameter UVs), `flat` (the same 3D mesh with
/// flattened UVs), `split` (both from the same camera, Catmull left, flattened right), `pattern` (the
/// flat pieces laid out in 2D from their UVs, with a scale bar in mm) and `heat` (a scalar field on the
/// 3D mesh through a colour map, with a legend). Meshes, seams and textures live on the GPU
/// (MeshBuffers, LineBuffers, ImageTexture) and are referenced, not owned.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/analysis/field_range.h"
#include "core/analysis/scalar_fields.h"
#include "render/camera.h"
#include "render/colormap.h"
#include "render/gl_context.h"
#include "render/line_buffers.h"
#include "render/line_overlay.h"
#include "render/mesh_buffers.h"
#include "render/placed_mesh.h"
#include "render/renderer.h"
#include "render/texture.h"

namespace unfurl::render {

enum class ViewMode { catmull, flat, split, pattern, heat };

/// Lower-case name of a view ("catmull", "flat", "split", "pattern", "heat").
const char* view_mode_name(ViewMode mode);

/// Where a heat-map scalar lives.
enum class ScalarLocation { vertex, face };

/// Heat-map settings.
struct HeatStyle {
  ColormapKind colormap = ColormapKind::viridis;
  ScalarLocation location = ScalarLocation::face;
  bool auto_range = true;  ///< range from the field's values by `rule` (else [min, max] below)
  /// With auto_range: how the range follows the values (core robust_range: Tukey's fences, symmetric
  /// about 0 for diverging maps, from a physical minimum); rule.symmetric is the viewer's "centre 0".
  RangeRule rule;
  double min = 0.0;
  double max = 1.0;
  std::string title;  ///< legend title, e.g. "log2 area ratio"
  /// Named values of a categorical field: the legend shows one swatch per class instead of a bar.
  std::vector<FieldClass> classes;
  bool legend = true;
  int legend_ticks = 5;
  Eigen::Vector3f nan_color{0.55f, 0.55f, 0.55f};
};

/// How surfaces are shaded and decorated.
struct SurfaceStyle {
  bool lighting = true;       ///< Blinn-Phong with a headlight (3D views)
  bool flat_shading = false;  ///< face normals instead of the smooth vertex normals
  bool color_pieces = false;  ///< tint each piece id with its own colour
  bool wireframe = false;     ///< triangle edges, from barycentric coordinates in the shader
  float wire_width = 1.0f;    ///< pixels
  Eigen::Vector3f wire_color{0.1f, 0.1f, 0.12f};
};

/// Seams and pattern outlines.
struct LineStyle {
  Eigen::Vector3f seam_color{0.86f, 0.12f, 0.1f};
  float seam_width = 2.5f;  ///< pixels
  Eigen::Vector3f outline_color{0.1f, 0.1f, 0.12f};
  float outline_width = 1.5f;  ///< pixels
  /// Colour and width (pixels) of Scene::highlight, e.g. the curve under the cursor.
  Eigen::Vector3f highlight_color{0.1f, 0.45f, 0.95f};
  float highlight_width = 4.0f;
  /// The marks of a sewing pattern over the pattern view (Scene::pattern_overlays, as the viewer
  /// draws them): grain lines, notches and, with a seam allowance, cut lines; pixels.
  Eigen::Vector3f grain_color{0.05f, 0.25f, 0.75f};
  float grain_width = 2.0f;
  Eigen::Vector3f notch_color{0.85f, 0.1f, 0.1f};
  float notch_width = 2.5f;
  Eigen::Vector3f cut_color{0.1f, 0.1f, 0.12f};
  float cut_width = 1.5f;
};

/// Everything render_scene needs. Which mesh each view uses:
///   catmull -> catmull; flat, heat, pattern -> flat; split -> catmull (left) and flat (right).
struct Scene {
  ViewMode mode = ViewMode::flat;
  const MeshBuffers* catmull = nullptr;  ///< 3D mesh whose UVs are Catmull's parameter coordinates
  /// The flattened surface: 3D meshes whose UVs are the flattening, in mm. One entry for a whole
  /// mesh ({&buffers}), or one per piece, each with its layout shift; drawn in order.
  std::vector<PlacedMesh> flat;
  const LineBuffers* seams = nullptr;  ///< 3D seam segments drawn over the 3D views (optional)
  /// 3D segments drawn over the seams in lines.highlight_color (optional).
  const LineBuffers* highlight = nullptr;
  /// More 3D lines over the 3D views (curves, parallels, isolines), drawn last, in order.
  std::vector<LineOverlay> overlays;
  /// Lines in the layout plane (x, y in the flat UVs' units, mm; z = 0) over the pattern view, drawn
  /// after the outlines, in order: a pattern's grain lines, notches and cut lines.
  std::vector<LineOverlay> pattern_overlays;

  OrbitCamera camera;            ///< catmull, flat, split, heat
  PatternCamera pattern_camera;  ///< pattern
  TextureStyle texture;          ///< texture through the flattened UVs (square in mm)
  double catmull_square = 0.05;  ///< texture.square for the Catmull UVs, in parameter units
  SurfaceStyle surface;
  LineStyle lines;
  HeatStyle heat;
  bool pattern_heat = false;    ///< colour the pattern with the heat map instead of the texture
  bool pattern_outline = true;  ///< draw the piece outlines in the pattern view
  bool scale_bar = true;        ///< scale bar in mm in the pattern view
  bool labels = true;           ///< labels over the two halves of the split view
  std::string catmull_label = "Catmull";
  std::string flat_label = "flattened";
  Eigen::Vector3f background{1.0f, 1.0f, 1.0f};
};

/// The range a heat map uses for `meshes` and the shares of the field's finite values it clips:
/// [min, max] of HeatStyle, or with auto_range core robust_range(values of all of them, rule) with
/// the values weighted by their share of the surface (field_weights), which leaves out outliers
/// ([0, 1] if the field has no finite value). Throws InvalidInput
/// if the list is empty, a mesh lacks the field or a fixed range has min >= max.
FieldRange heat_range(const std::vector<PlacedMesh>& meshes, const HeatStyle& heat);
/// heat_range of one mesh.
FieldRange heat_range(const MeshBuffers& mesh, const HeatStyle& heat);

/// The pattern camera showing `box` (UV bounds, mm) whole in a `width` x `height` pixel view, clear of
/// what the pattern view draws over the pieces: the heat legend at the right (when the pattern is a
/// heat map with a legend: its width for the heat style's title, classes and tick count, with room
/// for clipped-share notes) and the scale bar at the bottom. PatternCamera::framing's errors.
PatternCamera frame_pattern(const Scene& scene, const Eigen::AlignedBox2d& box, int width, int height,
                            double margin = 0.05);

/// Draws `scene` into the region of `target` (framebuffer, size, bottom-left origin x, y) of the
/// current context: clears the region (only it) to the background, draws the view into viewports
/// inside it (through the renderer's multisampled framebuffer of the region's size, resolved into the
/// region, when multisampling is on), then the heads-up display laid out in the region. Pixels
/// outside the region are left unchanged. Leaves `target` bound and the scissor test off.
/// Throws InvalidInput if the region is empty or has a negative origin, the view's mesh is missing,
/// it has no field for a heat map, or an image texture is asked for without an image; GlError on a
/// GL failure (a region reaching outside the framebuffer is clipped by GL, not detected).
void render_scene(Renderer& renderer, const Scene& scene, const RenderTarget& target);

/// Renders `scene` into the default framebuffer of `context` (made current) and reads it back.
Image render_to_image(GlContext& context, Renderer& renderer, const Scene& scene);

}  // namespace unfurl::render
