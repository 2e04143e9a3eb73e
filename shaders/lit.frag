// Per-fragment Phong (or the interpolated colour of the cheaper frequencies),
// written as round(255 * clamp(I, 0, 1)) by the RGBA8 target.
in vec3 v_position;
flat in vec3 v_normal;
#if PV_SHADING == 1
in vec3 v_color;
#elif PV_SHADING == 2
flat in vec3 v_color;
#endif

uniform PhongMaterial u_material;
uniform vec3 u_eye;

out vec4 frag_color;

void main() {
#if PV_SHADING == 0
  vec3 I = phong_shade(u_material, v_position, v_normal, u_eye);
#else
  vec3 I = v_color;
#endif
  // Nothing produces NaN above; this keeps a NaN from ever reaching a pixel.
  if (any(isnan(I))) I = vec3(0.0);
  frag_color = vec4(clamp(I, 0.0, 1.0), 1.0);
}
