#version 330 core
// Heads-up display colours: flat, colour map (the heat-map table), or bitmap-font glyph coverage.

in vec2 v_uv;
in vec4 v_color;
flat in int v_mode;

uniform sampler1D u_colormap;
uniform int u_colormap_size;
uniform sampler2D u_font;  // R8 atlas, 1 where a glyph pixel is set

out vec4 o_color;

void main() {
  if (v_mode == 1) {
    float n = float(u_colormap_size);
    float t = clamp(v_uv.x, 0.0, 1.0);
    o_color = vec4(texture(u_colormap, (t * (n - 1.0) + 0.5) / n).rgb, v_color.a);
  } else if (v_mode == 2) {
    o_color = vec4(v_color.rgb, v_color.a * texture(u_font, v_uv).r);
  } else {
    o_color = v_color;
  }
}
