#version 330 core
// Surface pass: positions in mm (3D views) or the flat layout (u, v, 0) (pattern view).
// Vertices are unindexed (three per triangle), so the corner index gives the barycentric coordinate.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in float a_vertex_scalar;
layout(location = 4) in float a_face_scalar;
layout(location = 5) in int a_piece;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform bool u_layout_2d;  // place each corner at (u, v, 0) instead of its 3D position
uniform mat2 u_uv_rotation;  // layout uv = u_uv_rotation a_uv + u_uv_offset: a piece placed in the layout
uniform vec2 u_uv_offset;    // (rotated, then moved) without re-uploading it
uniform int u_piece;       // >= 0: the piece id of every triangle drawn (else the a_piece attribute)

out vec3 v_view_position;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_barycentric;
out float v_vertex_scalar;
flat out float v_face_scalar;
flat out int v_piece;

void main() {
  vec2 uv = u_uv_rotation * a_uv + u_uv_offset;
  vec3 p = u_layout_2d ? vec3(uv, 0.0) : a_position;
  vec3 n = u_layout_2d ? vec3(0.0, 0.0, 1.0) : a_normal;
  vec4 view = u_model_view * vec4(p, 1.0);
  v_view_position = view.xyz;
  v_normal = mat3(u_model_view) * n;  // the model-view matrix is a rigid motion
  v_uv = uv;
  int corner = gl_VertexID % 3;
  v_barycentric = vec3(corner == 0, corner == 1, corner == 2);
  v_vertex_scalar = a_vertex_scalar;
  v_face_scalar = a_face_scalar;
  v_piece = u_piece >= 0 ? u_piece : a_piece;
  gl_Position = u_projection * view;
}
