// The Phong lighting contract in GLSL (docs/contract.md, Lighting). src/lighting/phong.cpp
// is the same function in C++, step for step; there the lights, two-sidedness
// and term switches are arguments, here a uniform array and variant defines.
// Variant defines: PV_LIGHT_COUNT (compile-time), PV_AMBIENT, PV_DIFFUSE,
// PV_SPECULAR (terms that can be non-zero), PV_TWO_SIDED, PV_UNGATED_SPECULAR.

struct PhongMaterial {   // seed symbols
  vec3 ambient;          // m_a
  vec3 diffuse;          // m_d
  vec3 specular;         // m_s
  float shininess;       // a >= 0
};

struct PhongLight {
  vec3 position;         // P_i, relative to the scene origin
  vec3 ambient;          // l_a
  vec3 diffuse;          // l_d
  vec3 specular;         // l_s
};

#if PV_LIGHT_COUNT > 0
uniform PhongLight u_lights[PV_LIGHT_COUNT];
#endif

// cos^a with the contract's a == 0 rule: pow(0, 0) is undefined in GLSL, so branch.
float specular_power(float cos_vr, float shininess) {
  return shininess == 0.0 ? 1.0 : pow(max(cos_vr, 0.0), shininess);
}

vec3 safe_normalize(vec3 v) {
  float len = length(v);
  return len > 0.0 ? v / len : vec3(0.0);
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
#if PV_LIGHT_COUNT > 0
  for (int i = 0; i < PV_LIGHT_COUNT; ++i) {
#if PV_AMBIENT
    total += m.ambient * u_lights[i].ambient;           // I_a = m_a * l_a
#endif
    vec3 L = safe_normalize(u_lights[i].position - point);  // zero at the light
    if (has_normal && dot(L, L) > 0.0) {
      float cos_nl = dot(N, L);                         // cos(N, L)
#if PV_DIFFUSE
      total += m.diffuse * u_lights[i].diffuse * max(cos_nl, 0.0);           // I_d
#endif
#if PV_SPECULAR
      vec3 R = 2.0 * cos_nl * N - L;                    // reflect L about N
      float cos_vr = max(dot(R, V), 0.0);               // cos(V, R)
#if PV_UNGATED_SPECULAR
      bool gate = true;                                 // teaching toggle only
#else
      bool gate = cos_nl > 0.0;                         // no highlight on the unlit side
#endif
      float f = gate ? specular_power(cos_vr, m.shininess) : 0.0;
      total += m.specular * u_lights[i].specular * f;   // I_s
#endif
    }
  }
#endif
  return total;
}

#if PV_VIEW != 0 && PV_LIGHT_COUNT > 0
// For the false-colour views: x = cos(N, L), y = cos(V, R), z = the specular
// factor (gated, with the a == 0 rule) of light i, as phong_shade computes them.
vec3 phong_cosines(int i, PhongMaterial m, vec3 point, vec3 normal, vec3 eye) {
  vec3 V = safe_normalize(eye - point);
  vec3 N = normal;
#if PV_TWO_SIDED
  if (dot(N, V) < 0.0) N = -N;
#endif
  vec3 L = safe_normalize(u_lights[i].position - point);
  if (dot(N, N) == 0.0 || dot(L, L) == 0.0) return vec3(0.0);
  float cos_nl = dot(N, L);
  vec3 R = 2.0 * cos_nl * N - L;
  float cos_vr = max(dot(R, V), 0.0);
  float f = cos_nl > 0.0 ? specular_power(cos_vr, m.shininess) : 0.0;
  return vec3(cos_nl, cos_vr, f);
}
#endif
