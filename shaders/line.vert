#version 330 core
// Line segments (seams, piece outlines): endpoints to clip space; line.geom widens them.

layout(location = 0) in vec3 a_position;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform float u_depth_bias;  // pulled toward the eye by this share of w so lines win over the surface

void main() {
  vec4 clip = u_projection * (u_model_view * vec4(a_position, 1.0));
  clip.z -= u_depth_bias * clip.w;
  gl_Position = clip;
}
