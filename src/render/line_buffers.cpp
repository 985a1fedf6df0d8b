#include "render/line_buffers.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "render/gl_context.h"

namespace unfurl::render {

LineBuffers::LineBuffers(const std::vector<Segment3>& segments) : num_segments_(static_cast<int>(segments.size())) {
  std::vector<float> xyz;
  xyz.reserve(segments.size() * 6);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for (const Eigen::Vector3d& p : segments[i]) {
      if (!p.allFinite()) {
        throw InvalidInput(error_message("LineBuffers", "segment " + std::to_string(i) + " has a non-finite endpoint"));
      }
      for (int k = 0; k < 3; ++k) xyz.push_back(static_cast<float>(p[k]));
    }
  }
  vao_ = GlVertexArray::create();
  vbo_ = GlBuffer::create();
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xyz.size() * sizeof(float)), xyz.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl_error("LineBuffers");
}

void LineBuffers::draw() const {
  if (num_segments_ == 0) return;
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_LINES, 0, 2 * num_segments_);
  glBindVertexArray(0);
}

}  // namespace unfurl::render
