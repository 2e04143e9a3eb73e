// Per-fragment Phong (or the interpolated colour of the cheaper frequencies),
// written as round(255 * clamp(I, 0, 1)) by the RGBA8 target.
// PV_VIEW: 0 lit, 1 cos(N,L), 2 cos(V,R), 3 cos^a(V,R) of light u_view_light
// in false colour, 4 lit with pixels where I is clamped above 1 marked magenta.
in vec3 v_position;
#if PV_NORMAL_BUFFER
uniform samplerBuffer u_face_normals;   // one unit (or zero) normal per triangle, texture unit 0
#else
flat in vec3 v_normal;
#endif
#if PV_SHADING == 1
in vec3 v_color;
#elif PV_SHADING == 2
flat in vec3 v_color;
#endif

uniform PhongMaterial u_material;
uniform vec3 u_eye;
uniform int u_view_light;

out vec4 frag_color;

// Signed false colour: -1 blue, 0 black, +1 white-yellow.
vec3 false_colour(float v) {
  return v < 0.0 ? vec3(0.1, 0.3, 1.0) * min(-v, 1.0) : mix(vec3(0.0), vec3(1.0, 0.95, 0.6), min(v, 1.0));
}

void main() {
#if PV_NORMAL_BUFFER
  vec3 v_normal = texelFetch(u_face_normals, gl_PrimitiveID).xyz;
#endif
#if PV_SHADING == 0
  vec3 I = phong_shade(u_material, v_position, v_normal, u_eye);
#else
  vec3 I = v_color;
#endif
  // Nothing produces NaN above; this keeps a NaN from ever reaching a pixel.
  if (any(isnan(I))) I = vec3(0.0);
#if PV_VIEW >= 1 && PV_VIEW <= 3 && PV_LIGHT_COUNT > 0
  vec3 c = phong_cosines(u_view_light, u_material, v_position, v_normal, u_eye);
  I = false_colour(PV_VIEW == 1 ? c.x : PV_VIEW == 2 ? c.y : c.z);
#elif PV_VIEW == 4
  if (any(greaterThan(I, vec3(1.0)))) I = vec3(1.0, 0.0, 1.0);
#endif
  frag_color = vec4(clamp(I, 0.0, 1.0), 1.0);
}
