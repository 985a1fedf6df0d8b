#pragma once
/// Line segments on the GPU: seams (3D edge pairs) and flat-pattern outlines, drawn widened to a pixel
/// width by shaders/line.geom.
#include <glad/gl.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "render/gl_name.h"

namespace unfurl::render {

/// One segment, two endpoints (mm).
using Segment3 = std::array<Eigen::Vector3d, 2>;

/// A vertex array of segments (GL_LINES, attribute 0 = position). Needs a current context; move-only.
class LineBuffers {
 public:
  /// Uploads the segments. Throws InvalidInput for a non-finite coordinate (naming the segment).
  explicit LineBuffers(const std::vector<Segment3>& segments);

  int num_segments() const { return num_segments_; }
  /// Issues the draw call (the line program must be in use).
  void draw() const;

 private:
  GlVertexArray vao_;
  GlBuffer vbo_;
  int num_segments_ = 0;
};

}  // namespace unfurl::render
