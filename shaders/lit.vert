// Flat-shaded geometry: positions relative to the scene origin, one normal per polygon.
// PV_SHADING: 0 per fragment (Phong), 1 per vertex (Gouraud), 2 per face (at the centroid).
// PV_NORMAL_BUFFER: indexed triangles drawn as plain triangles whose corners
// are pulled here: corner gl_VertexID's vertex from the index buffer, its
// position from the float positions, and the triangle's number,
// gl_VertexID / 3, passed on flat for the fragment shader's normal lookup.
// PV_PULL_RGB32: a position is one RGB32F texel (GL 4.0), else three R32F ones.
// (llvmpipe makes gl_PrimitiveID cost about half of a 1M-triangle frame.)
#if PV_NORMAL_BUFFER
uniform usamplerBuffer u_corner_vertex;  // the index buffer, one texel per corner
uniform samplerBuffer u_vertex_floats;   // the float positions: one RGB32F or three R32F texels per vertex
flat out int v_face;
#else
layout(location = 0) in vec3 a_position;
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
#if PV_NORMAL_BUFFER
#if PV_PULL_RGB32
  vec3 a_position = texelFetch(u_vertex_floats, int(texelFetch(u_corner_vertex, gl_VertexID).r)).xyz;
#else
  int v = 3 * int(texelFetch(u_corner_vertex, gl_VertexID).r);
  vec3 a_position = vec3(texelFetch(u_vertex_floats, v).r, texelFetch(u_vertex_floats, v + 1).r,
                         texelFetch(u_vertex_floats, v + 2).r);
#endif
  v_face = gl_VertexID / 3;
#endif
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
