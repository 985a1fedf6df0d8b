#version 330 core
// Surface colour: procedural texture (checker / stripes / grid, period u_square in UV units, analytically
// box-filtered over the pixel footprint with fwidth), image texture, or a heat map through a colour-map
// table; then piece tint, Blinn-Phong headlight shading and a barycentric wireframe.

in vec3 v_view_position;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_barycentric;
in float v_vertex_scalar;
flat in float v_face_scalar;
flat in int v_piece;

// Colour source: 0 = texture, 1 = heat map.
uniform int u_color_source;
// Texture kind: 0 = plain, 1 = checker, 2 = stripes, 3 = grid, 4 = image.
uniform int u_texture_kind;
uniform float u_square;          // checker square / stripe width / grid spacing, UV units (mm if flat)
uniform float u_grid_line;       // grid line width as a fraction of the spacing
uniform vec3 u_color_a;          // light squares, background of stripes and grid
uniform vec3 u_color_b;          // dark squares, stripes, grid lines
uniform sampler2D u_image;       // one image tile spans u_square x u_square

// Heat map: 0 = per-vertex scalar, 1 = per-face scalar.
uniform int u_scalar_location;
uniform vec2 u_range;            // values mapped to the two ends of the colour map
uniform sampler1D u_colormap;
uniform int u_colormap_size;     // entries in the table (texel centres hold the table exactly)
uniform vec3 u_nan_color;

uniform bool u_piece_tint;
uniform bool u_lighting;
uniform bool u_flat_shading;
uniform bool u_wireframe;
uniform float u_wire_width;      // pixels
uniform vec3 u_wire_color;

out vec4 o_color;

const vec3 k_piece_palette[8] = vec3[8](
    vec3(0.894, 0.102, 0.110), vec3(0.216, 0.494, 0.722), vec3(0.302, 0.686, 0.290),
    vec3(0.596, 0.306, 0.639), vec3(1.000, 0.498, 0.000), vec3(0.651, 0.337, 0.157),
    vec3(0.969, 0.506, 0.749), vec3(0.200, 0.700, 0.700));

// Integral from 0 to x of the square wave of period 2 that is 0 on [0, 1) and 1 on [1, 2).
vec2 square_wave_integral(vec2 x) {
  vec2 k = floor(x * 0.5);
  return k + max(x - 2.0 * k - 1.0, 0.0);
}

// Box-filtered value of that square wave over [x - w/2, x + w/2] (w is the pixel footprint).
vec2 filtered_square_wave(vec2 x, vec2 w) {
  return (square_wave_integral(x + 0.5 * w) - square_wave_integral(x - 0.5 * w)) / w;
}

// Box-filtered coverage of lines of width `line` (fraction of the period) centred on the integers.
vec2 filtered_lines(vec2 x, vec2 w, float line) {
  vec2 a = x + 0.5 * line;  // lines occupy fract(a) < line
  vec2 hi = a + 0.5 * w;
  vec2 lo = a - 0.5 * w;
  vec2 integral_hi = floor(hi) * line + min(fract(hi), vec2(line));
  vec2 integral_lo = floor(lo) * line + min(fract(lo), vec2(line));
  return (integral_hi - integral_lo) / w;
}

vec3 texture_color() {
  vec2 p = v_uv / u_square;
  vec2 w = max(fwidth(p), vec2(1e-5));
  if (u_texture_kind == 1) {
    vec2 s = filtered_square_wave(p, w);
    // XOR of the two square waves, filtered separably: a(1-b) + b(1-a).
    float dark = s.x * (1.0 - s.y) + s.y * (1.0 - s.x);
    return mix(u_color_a, u_color_b, dark);
  }
  if (u_texture_kind == 2) {
    float dark = filtered_square_wave(p, w).x;
    return mix(u_color_a, u_color_b, dark);
  }
  if (u_texture_kind == 3) {
    vec2 l = filtered_lines(p, w, u_grid_line);
    float line = l.x + l.y - l.x * l.y;
    return mix(u_color_a, u_color_b, line);
  }
  if (u_texture_kind == 4) {
    return texture(u_image, p).rgb;
  }
  return u_color_a;
}

vec3 heat_color() {
  float s = (u_scalar_location == 0) ? v_vertex_scalar : v_face_scalar;
  if (isnan(s)) return u_nan_color;
  float span = u_range.y - u_range.x;
  float t = clamp(span > 0.0 ? (s - u_range.x) / span : 0.5, 0.0, 1.0);
  float n = float(u_colormap_size);
  return texture(u_colormap, (t * (n - 1.0) + 0.5) / n).rgb;
}

void main() {
  vec3 color;
  if (u_color_source == 1) {
    color = heat_color();
  } else {
    color = texture_color();
    if (u_piece_tint) {
      vec3 tint = k_piece_palette[v_piece % 8];
      color = tint * (0.35 + 0.65 * color);
    }
  }

  if (u_lighting) {
    vec3 n = u_flat_shading ? cross(dFdx(v_view_position), dFdy(v_view_position)) : v_normal;
    n = normalize(n);
    vec3 to_eye = normalize(-v_view_position);
    if (dot(n, to_eye) < 0.0) n = -n;  // two-sided
    // Headlight: the light sits at the eye, so the half vector is the view direction.
    float diffuse = max(dot(n, to_eye), 0.0);
    float specular = pow(diffuse, 48.0);
    color = color * (0.28 + 0.72 * diffuse) + vec3(0.18 * specular);
  }

  if (u_wireframe) {
    vec3 d = fwidth(v_barycentric);
    vec3 a = smoothstep(d * (u_wire_width - 0.5), d * (u_wire_width + 0.5), v_barycentric);
    float edge = 1.0 - min(min(a.x, a.y), a.z);
    color = mix(color, u_wire_color, edge);
  }

  o_color = vec4(clamp(color, 0.0, 1.0), 1.0);
}
