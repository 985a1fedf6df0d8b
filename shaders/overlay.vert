#version 330 core
// Heads-up display (legend, scale bar, labels) in pixel coordinates, origin at the top left.

layout(location = 0) in vec2 a_position;  // pixels
layout(location = 1) in vec2 a_uv;        // colour-map parameter in x (mode 1)
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_mode;     // 0 = solid, 1 = colour map at a_uv.x

uniform vec2 u_viewport_size;

out vec2 v_uv;
out vec4 v_color;
flat out int v_mode;

void main() {
  vec2 ndc = vec2(a_position.x / u_viewport_size.x * 2.0 - 1.0, 1.0 - a_position.y / u_viewport_size.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
  v_uv = a_uv;
  v_color = a_color;
  v_mode = int(a_mode + 0.5);
}
