// The shadow-map lookup of a light's pass (docs/contract.md, Light casters and
// shadows): vis of the pass's light at a point, by its map. PV_SHADOW_MAP: 0 none,
// 1 a 2D map (spot: perspective over the cone; directional: orthographic over the
// scene's bounds), 2 a cube map around a point light.
#if PV_SHADOW_MAP
uniform vec3 u_map_light;       // the light's position (relative to the scene origin)
uniform vec3 u_map_towards;     // directional: the unit vector towards the light
uniform bool u_map_directional;
uniform vec2 u_map_texel;       // a texel's world size at light depth w: x + y * w
uniform float u_map_size;       // texels a side
uniform int u_pcf_radius;       // 0: one comparison; 1, 2: a 3 x 3, 5 x 5 filter
uniform bool u_map_reversed;    // window depth z / w (reversed, clip [0, 1]) or (z / w + 1) / 2
#if PV_SHADOW_MAP == 1
uniform sampler2DShadow u_shadow_map;  // texture unit 1, compared GEQUAL (reversed) or LEQUAL
uniform mat4 u_map_matrix;
#else
uniform samplerCubeShadow u_shadow_cube;  // texture unit 2
uniform mat4 u_map_matrix[6];             // per face: +X, -X, +Y, -Y, +Z, -Z
#endif

// The lookup point moves off the face towards the light by this many texels more
// than the filter's radius: the face's own depth, quantised to a texel, then lies
// behind it at any angle up to 90 degrees (docs/guide/effects-and-shadows.md: the bias).
const float kNormalOffsetTexels = 0.75;

float map_depth(vec4 clip) { return u_map_reversed ? clip.z / clip.w : 0.5 * clip.z / clip.w + 0.5; }

#if PV_SHADOW_MAP == 2
int cube_face(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x > 0.0 ? 0 : 1;
  if (a.y >= a.z) return d.y > 0.0 ? 2 : 3;
  return d.z > 0.0 ? 4 : 5;
}
#endif

float shadow_map_vis(vec3 point, vec3 normal) {
  vec3 L = u_map_directional ? u_map_towards : safe_normalize(u_map_light - point);
  vec3 N = dot(normal, L) < 0.0 ? -normal : normal;  // the side of the face the light is on
  float offset = float(u_pcf_radius) + kNormalOffsetTexels;
  float taps = float((2 * u_pcf_radius + 1) * (2 * u_pcf_radius + 1));
  float sum = 0.0;
#if PV_SHADOW_MAP == 1
  vec4 c = u_map_matrix * vec4(point, 1.0);
  vec3 q = point + N * (offset * (u_map_texel.x + u_map_texel.y * c.w));
  c = u_map_matrix * vec4(q, 1.0);
  vec2 uv = 0.5 * c.xy / c.w + 0.5;
  float ref = map_depth(c);
  for (int j = -u_pcf_radius; j <= u_pcf_radius; ++j)
    for (int i = -u_pcf_radius; i <= u_pcf_radius; ++i)
      sum += texture(u_shadow_map, vec3(uv + vec2(i, j) / u_map_size, ref));
#else
  vec3 d = point - u_map_light;
  float major = max(abs(d.x), max(abs(d.y), abs(d.z)));  // the depth on d's face
  vec3 q = point + N * (offset * u_map_texel.y * major);
  d = q - u_map_light;
  int face = cube_face(d);
  float ref = map_depth(u_map_matrix[face] * vec4(q, 1.0));
  // The filter steps one texel across the face: 2 / size of the major axis.
  vec3 axis = face < 2 ? vec3(1, 0, 0) : face < 4 ? vec3(0, 1, 0) : vec3(0, 0, 1);
  vec3 e1 = axis.x > 0.0 ? vec3(0, 1, 0) : vec3(1, 0, 0);
  vec3 e2 = cross(axis, e1);
  float step_len = 2.0 * abs(dot(d, axis)) / u_map_size;
  for (int j = -u_pcf_radius; j <= u_pcf_radius; ++j)
    for (int i = -u_pcf_radius; i <= u_pcf_radius; ++i)
      sum += texture(u_shadow_cube, vec4(d + (float(i) * e1 + float(j) * e2) * step_len, ref));
#endif
  return sum / taps;
}
#endif
