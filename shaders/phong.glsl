// The lighting equation in GLSL (docs/contract.md, Lighting; Light casters and
// shadows). src/lighting/phong.cpp is the same function in C++, step for step;
// there the lights, two-sidedness and term switches are arguments, here a
// uniform array and variant defines.
// Variant defines: PV_LIGHT_COUNT (compile-time), PV_AMBIENT, PV_DIFFUSE,
// PV_SPECULAR (terms that can be non-zero), PV_TWO_SIDED, PV_UNGATED_SPECULAR;
// PV_EMISSION (m_e), PV_SCENE_AMBIENT (m_a*g_a), PV_ATTENUATION, PV_SPOT,
// PV_DIRECTIONAL (the light types beyond point), PV_SPECULAR_MODEL (0 Phong's
// R.V, 1 Blinn's N.H, 2 either, chosen by u_blinn: the full shader);
// PV_SHADOWS: the exact shadow method's passes, which weigh the terms (below).

struct PhongMaterial {   // seed symbols
  vec3 ambient;          // m_a
  vec3 diffuse;          // m_d
  vec3 specular;         // m_s
  float shininess;       // a >= 0
  vec3 emission;         // m_e
};

struct PhongLight {
  vec3 position;         // P_i, relative to the scene origin
  vec3 ambient;          // l_a
  vec3 diffuse;          // l_d
  vec3 specular;         // l_s
  int type;              // 0 point, 1 directional, 2 spot
  vec3 direction;        // unit: the way the light travels (directional; spot axis)
  float cos_cutoff;      // cos of the cone's half-angle (spot)
  float spot_exponent;   // e >= 0 (spot)
  vec3 attenuation;      // [k_c, k_l, k_q]
};

#if PV_LIGHT_COUNT > 0
uniform PhongLight u_lights[PV_LIGHT_COUNT];
#endif
uniform vec3 u_scene_ambient;  // g_a
#if PV_SHADOWS
// vis by passes: the base pass draws m_e, m_a*g_a, every ambient term and the
// direct terms of lights without a shadow pass; each shadowed light then adds
// its direct terms where its stencil count says the point sees it.
uniform float u_base_gain;                     // m_e and m_a*g_a
#if PV_LIGHT_COUNT > 0
uniform float u_ambient_gain[PV_LIGHT_COUNT];  // att*spot*m_a*l_a
uniform float u_direct_gain[PV_LIGHT_COUNT];   // att*spot*(I_d + I_s)
#endif
#endif
uniform bool u_blinn;          // PV_SPECULAR_MODEL == 2 only

// cos^a with the contract's a == 0 rule: pow(0, 0) is undefined in GLSL, so branch.
float specular_power(float cos_vr, float shininess) {
  return shininess == 0.0 ? 1.0 : pow(max(cos_vr, 0.0), shininess);
}

vec3 safe_normalize(vec3 v) {
  float len = length(v);
  return len > 0.0 ? v / len : vec3(0.0);
}

#if PV_LIGHT_COUNT > 0
// L (zero when the light is at O) and att * spot of light i at O.
float light_ray(int i, vec3 point, out vec3 L) {
#if PV_DIRECTIONAL
  if (u_lights[i].type == 1) {
    L = -u_lights[i].direction;                         // from infinitely far: att = 1
    return 1.0;
  }
#endif
  L = safe_normalize(u_lights[i].position - point);
  float k = 1.0;
#if PV_ATTENUATION
  float d = length(u_lights[i].position - point);
  vec3 c = u_lights[i].attenuation;                     // [k_c, k_l, k_q]
  float denom = c.x + c.y * d + c.z * d * d;
  k = denom > 0.0 ? min(1.0 / denom, 1e30) : d > 0.0 ? 1e30 : 0.0;  // att; at O 1/k_c, 0 if k_c = 0
#endif
#if PV_SPOT
  if (u_lights[i].type == 2 && dot(L, L) > 0.0) {
    float s = dot(-L, u_lights[i].direction);           // cos of the angle off the axis
    float e = u_lights[i].spot_exponent;
    k *= s >= u_lights[i].cos_cutoff ? (e == 0.0 ? 1.0 : pow(s, e)) : 0.0;  // spot
  }
#endif
  return k;
}
#endif

// The cosine the specular power is taken of: max(R.V, 0) (Phong) or max(N.H, 0)
// (Blinn); has_h is false where Blinn's H is undefined (L + V = 0: no highlight).
float specular_cosine(vec3 N, vec3 L, vec3 V, float cos_nl, out bool has_h) {
  has_h = true;
#if PV_SPECULAR_MODEL != 1
  vec3 R = 2.0 * cos_nl * N - L;                        // reflect L about N
  float cos_vr = max(dot(R, V), 0.0);                   // cos(V, R)
#endif
#if PV_SPECULAR_MODEL != 0
  vec3 H = safe_normalize(L + V);                       // Blinn's half vector
  float cos_nh = max(dot(N, H), 0.0);                   // cos(N, H)
#endif
#if PV_SPECULAR_MODEL == 0
  return cos_vr;
#elif PV_SPECULAR_MODEL == 1
  has_h = dot(H, H) > 0.0;
  return cos_nh;
#else
  has_h = !u_blinn || dot(H, H) > 0.0;
  return u_blinn ? cos_nh : cos_vr;
#endif
}

// I at point O with face normal N (unit, or zero for a degenerate face), seen from E.
vec3 phong_shade(PhongMaterial m, vec3 point, vec3 normal, vec3 eye) {
  vec3 V = safe_normalize(eye - point);                 // to the viewer
  vec3 N = normal;
#if PV_TWO_SIDED
  if (dot(N, V) < 0.0) N = -N;                          // face the viewer
#endif
  bool has_normal = dot(N, N) > 0.0;
  vec3 total = vec3(0.0);
#if PV_EMISSION
  total += m.emission;                                  // m_e
#endif
#if PV_SCENE_AMBIENT
  total += m.ambient * u_scene_ambient;                 // m_a * g_a
#endif
#if PV_SHADOWS
  total *= u_base_gain;
#endif
#if PV_LIGHT_COUNT > 0
  for (int i = 0; i < PV_LIGHT_COUNT; ++i) {
    vec3 L;
    float k = light_ray(i, point, L);                   // att * spot
#if PV_SHADOWS
    float k_ambient = k * u_ambient_gain[i];
    k *= u_direct_gain[i];                              // vis, by passes
#else
    float k_ambient = k;
#endif
#if PV_AMBIENT
    total += k_ambient * (m.ambient * u_lights[i].ambient);  // I_a = m_a * l_a: never shadowed
#endif
    if (has_normal && dot(L, L) > 0.0) {
      float cos_nl = dot(N, L);                         // cos(N, L)
#if PV_DIFFUSE
      total += k * (m.diffuse * u_lights[i].diffuse * max(cos_nl, 0.0));    // I_d
#endif
#if PV_SPECULAR
      bool has_h;
      float cos_s = specular_cosine(N, L, V, cos_nl, has_h);
#if PV_UNGATED_SPECULAR
      bool gate = has_h;                                // teaching toggle only
#else
      bool gate = cos_nl > 0.0 && has_h;                // no highlight on the unlit side
#endif
      float f = gate ? specular_power(cos_s, m.shininess) : 0.0;
      total += k * (m.specular * u_lights[i].specular * f);  // I_s
#endif
    }
  }
#endif
  return total;
}

#if PV_VIEW != 0 && PV_LIGHT_COUNT > 0
// For the false-colour views: x = cos(N, L), y = the specular cosine (R.V or
// N.H), z = the specular factor (gated, with the a == 0 rule) of light i.
vec3 phong_cosines(int i, PhongMaterial m, vec3 point, vec3 normal, vec3 eye) {
  vec3 V = safe_normalize(eye - point);
  vec3 N = normal;
#if PV_TWO_SIDED
  if (dot(N, V) < 0.0) N = -N;
#endif
  vec3 L;
  light_ray(i, point, L);
  if (dot(N, N) == 0.0 || dot(L, L) == 0.0) return vec3(0.0);
  float cos_nl = dot(N, L);
  bool has_h;
  float cos_s = specular_cosine(N, L, V, cos_nl, has_h);
  float f = cos_nl > 0.0 && has_h ? specular_power(cos_s, m.shininess) : 0.0;
  return vec3(cos_nl, cos_s, f);
}
#endif
