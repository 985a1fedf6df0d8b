#version 330 core
// Heads-up display colours: flat (rectangles and text strokes) or colour map (the heat-map table).

in vec2 v_uv;
in vec4 v_color;
flat in int v_mode;

uniform sampler1D u_colormap;
uniform int u_colormap_size;

out vec4 o_color;

void main() {
  if (v_mode == 1) {
    float n = float(u_colormap_size);
    float t = clamp(v_uv.x, 0.0, 1.0);
    o_color = vec4(texture(u_colormap, (t * (n - 1.0) + 0.5) / n).rgb, v_color.a);
  } else {
    o_color = v_color;
  }
}
