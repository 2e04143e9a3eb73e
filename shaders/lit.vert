// Flat-shaded geometry: positions relative to the scene origin, one normal per polygon.
// PV_SHADING: 0 per fragment (Phong), 1 per vertex (Gouraud), 2 per face (at the centroid).
// PV_NORMAL_BUFFER: indexed triangles; the fragment shader reads each
// triangle's normal by gl_PrimitiveID, so no normal passes through here.
layout(location = 0) in vec3 a_position;
#if !PV_NORMAL_BUFFER
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_centroid;   // only read per face
#endif

uniform mat4 u_view_projection;
uniform PhongMaterial u_material;
uniform vec3 u_eye;

invariant gl_Position;  // the depth-only and priority passes must rasterise the same depth
out vec3 v_position;
#if !PV_NORMAL_BUFFER
flat out vec3 v_normal;
#endif
#if PV_SHADING == 1
out vec3 v_color;
#elif PV_SHADING == 2
flat out vec3 v_color;
#endif

void main() {
  v_position = a_position;
#if !PV_NORMAL_BUFFER
  v_normal = a_normal;
#endif
#if PV_SHADING == 1
  v_color = phong_shade(u_material, a_position, a_normal, u_eye);
#elif PV_SHADING == 2
  v_color = phong_shade(u_material, a_centroid, a_normal, u_eye);
#endif
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
