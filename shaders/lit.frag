// Per-fragment Phong (or the interpolated colour of the cheaper frequencies),
// written as round(255 * clamp(I, 0, 1)) by the RGBA8 target.
// PV_VIEW: 0 lit, 1 cos(N,L), 2 cos(V,R), 3 cos^a(V,R) of light u_view_light
// in false colour, 4 lit with pixels where I is clamped above 1 marked magenta,
// 5 shadow of light u_view_light: lit pale yellow, shadowed blue, facing away grey
// (docs/contract.md, Light casters and shadows; the light's pass adds lit - shadowed).
// PV_SHADOW_MAP (shaders/shadow_map.glsl): a shadow-map light pass, its terms times vis.
// PV_PRIORITY: the coincident-faces pass (docs/contract.md, Visibility): only
// fragments within a tolerance of the nearest depth (u_nearest_depth, from a
// depth-only pass) are kept, and their depth becomes the drawing priority, so
// the depth test lets the lowest (object, face) win among coincident surfaces.
in vec3 v_position;
#if PV_NORMAL_BUFFER
// One normal per triangle, texture unit 0: octahedral (geometry/octahedral_normal.hpp),
// x above 1 for the zero normal of a degenerate triangle.
uniform samplerBuffer u_face_normals;
flat in int v_face;  // the triangle's number in its mesh (lit.vert)
#define PV_FACE v_face

vec3 face_normal() {
  vec2 e = texelFetch(u_face_normals, PV_FACE).xy;
  if (e.x > 1.5) return vec3(0.0);
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * mix(vec2(-1.0), vec2(1.0), greaterThanEqual(n.xy, vec2(0.0)));
  return normalize(n);
}
#else
#define PV_FACE gl_PrimitiveID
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

#if PV_PRIORITY
uniform sampler2D u_nearest_depth;
uniform float u_depth_sign;         // +1 reversed (nearer is larger), -1 classic
uniform float u_depth_at_infinity;  // window depth = a + b / d; this is a
uniform float u_tie_rel, u_tie_abs;
uniform int u_priority_base;        // triangles of the objects before this one

void keep_coincident_only() {
  float nearest = texelFetch(u_nearest_depth, ivec2(gl_FragCoord.xy), 0).r;
  float z = gl_FragCoord.z;
  if (u_depth_sign * (z - nearest) < -(u_tie_rel * abs(z - u_depth_at_infinity) + u_tie_abs)) discard;
  // Triangles are drawn in (object, face) order: a lower priority is a lower face.
  gl_FragDepth = float(u_priority_base + PV_FACE + 1) / 16777215.0;
}
#endif

// Signed false colour: -1 blue, 0 black, +1 white-yellow.
vec3 false_colour(float v) {
  return v < 0.0 ? vec3(0.1, 0.3, 1.0) * min(-v, 1.0) : mix(vec3(0.0), vec3(1.0, 0.95, 0.6), min(v, 1.0));
}

void main() {
#if PV_PRIORITY
  keep_coincident_only();
#endif
#if PV_NORMAL_BUFFER
  vec3 v_normal = face_normal();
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
#elif PV_VIEW == 5 && PV_LIGHT_COUNT > 0
  const vec3 lit = vec3(1.0, 0.85, 0.6), shadowed = vec3(0.0, 0.2, 0.6), away = vec3(0.3);
  bool facing = phong_cosines(u_view_light, u_material, v_position, v_normal, u_eye).x > 0.0;
#if PV_SHADOWS
  bool has_pass = u_direct_gain[u_view_light] == 0.0;  // in the base pass: the light's pass adds it
  if (u_base_gain > 0.0) I = !facing ? away : has_pass ? shadowed : lit;
  else I = facing && u_direct_gain[u_view_light] > 0.0 ? lit - shadowed : vec3(0.0);
#else
  I = facing ? lit : away;
#endif
#endif
#if PV_SHADOW_MAP
  I *= shadow_map_vis(v_position, v_normal);  // a light's pass: I is that light's direct terms alone
#endif
  frag_color = vec4(clamp(I, 0.0, 1.0), 1.0);
}
