#version 330 core
// Solid line colour with a one-pixel antialiased rim.

in float v_across;

uniform vec3 u_color;
uniform float u_width;  // pixels, as in line.geom

out vec4 o_color;

void main() {
  float half_width = 0.5 * u_width + 0.5;
  float distance_px = abs(v_across) * half_width;
  float coverage = clamp(0.5 * u_width + 0.5 - distance_px, 0.0, 1.0);
  o_color = vec4(u_color, coverage);
}
