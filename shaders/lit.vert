// Flat-shaded geometry: positions relative to the scene origin, one normal per polygon.
// PV_SHADING: 0 per fragment (Phong), 1 per vertex (Gouraud), 2 per face (at the centroid).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_centroid;   // only read per face

uniform mat4 u_view_projection;
uniform PhongMaterial u_material;
uniform vec3 u_eye;

out vec3 v_position;
flat out vec3 v_normal;
#if PV_SHADING == 1
out vec3 v_color;
#elif PV_SHADING == 2
flat out vec3 v_color;
#endif

void main() {
  v_position = a_position;
  v_normal = a_normal;
#if PV_SHADING == 1
  v_color = phong_shade(u_material, a_position, a_normal, u_eye);
#elif PV_SHADING == 2
  v_color = phong_shade(u_material, a_centroid, a_normal, u_eye);
#endif
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
