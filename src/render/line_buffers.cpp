#include "render/line_buffers.h"

#include <cmath>
#include <string>
#include <utility>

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
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xyz.size() * sizeof(float)), xyz.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl_error("LineBuffers");
}

LineBuffers::LineBuffers(LineBuffers&& other) noexcept
    : vao_(std::exchange(other.vao_, 0)), vbo_(std::exchange(other.vbo_, 0)), num_segments_(other.num_segments_) {}

LineBuffers& LineBuffers::operator=(LineBuffers&& other) noexcept {
  if (this != &other) {
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    vao_ = std::exchange(other.vao_, 0);
    vbo_ = std::exchange(other.vbo_, 0);
    num_segments_ = other.num_segments_;
  }
  return *this;
}

LineBuffers::~LineBuffers() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
}

void LineBuffers::draw() const {
  if (num_segments_ == 0) return;
  glBindVertexArray(vao_);
  glDrawArrays(GL_LINES, 0, 2 * num_segments_);
  glBindVertexArray(0);
}

}  // namespace unfurl::render
