#version 330 core
// Expands each segment into a screen-aligned quad u_width pixels wide (core profile has no wide lines).

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport_size;  // pixels
uniform float u_width;         // pixels

out float v_across;  // -1 .. 1 across the line, for antialiased edges

void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  // Clip against the near plane so that w > 0 for both ends before dividing.
  const float eps = 1e-5;
  if (p0.w < eps && p1.w < eps) return;
  if (p0.w < eps) p0 = mix(p0, p1, (eps - p0.w) / (p1.w - p0.w));
  if (p1.w < eps) p1 = mix(p1, p0, (eps - p1.w) / (p0.w - p1.w));
  vec2 s0 = p0.xy / p0.w * 0.5 * u_viewport_size;
  vec2 s1 = p1.xy / p1.w * 0.5 * u_viewport_size;
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  float half_width = 0.5 * u_width + 0.5;  // half a pixel more for the antialiased rim
  vec2 normal = vec2(-dir.y, dir.x) * half_width;
  vec2 along = dir * 0.5;                  // extend the ends by half a pixel
  vec2 to_ndc = 2.0 / u_viewport_size;
  vec2 o0a = (-along + normal) * to_ndc * p0.w;
  vec2 o0b = (-along - normal) * to_ndc * p0.w;
  vec2 o1a = (along + normal) * to_ndc * p1.w;
  vec2 o1b = (along - normal) * to_ndc * p1.w;
  gl_Position = p0 + vec4(o0a, 0.0, 0.0); v_across = 1.0;  EmitVertex();
  gl_Position = p0 + vec4(o0b, 0.0, 0.0); v_across = -1.0; EmitVertex();
  gl_Position = p1 + vec4(o1a, 0.0, 0.0); v_across = 1.0;  EmitVertex();
  gl_Position = p1 + vec4(o1b, 0.0, 0.0); v_across = -1.0; EmitVertex();
  EndPrimitive();
}
