// One closed shadow volume per triangle (docs/contract.md, Light casters and
// shadows): the triangle turned to face the light, moved behind itself by a
// depth-resolution offset, its copy projected to infinity (w = 0) away from the
// light, and the three sides between them, all wound outward. Per-triangle
// volumes need no adjacency, so open and non-manifold meshes work; counted
// z-fail (with depth clamping) they also work with the eye inside a volume.
layout(triangles) in;
layout(triangle_strip, max_vertices = 24) out;

in vec3 g_position[];
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_light_position;   // point and spot lights, relative to the scene origin
uniform vec3 u_light_direction;  // unit, the way a directional light travels
uniform int u_directional;
uniform float u_offset_rel;      // cap offset = u_offset_rel * d + u_offset_sq * d^2 at eye distance d
uniform float u_offset_sq;

vec4 to_infinity(vec3 p) { return vec4(u_directional != 0 ? u_light_direction : p - u_light_position, 0.0); }

void emit_triangle(vec4 a, vec4 b, vec4 c) {
  gl_Position = u_view_projection * a;
  EmitVertex();
  gl_Position = u_view_projection * b;
  EmitVertex();
  gl_Position = u_view_projection * c;
  EmitVertex();
  EndPrimitive();
}

void main() {
  vec3 p[3] = vec3[3](g_position[0], g_position[1], g_position[2]);
  vec3 n = cross(p[1] - p[0], p[2] - p[0]);
  vec3 to_light = u_directional != 0 ? -u_light_direction : u_light_position - p[0];
  float side = dot(n, to_light);
  if (side == 0.0 || dot(n, n) == 0.0) return;  // the light in the triangle's plane: no volume
  if (side < 0.0) {                             // face the light: the volume lies behind the cap
    vec3 t = p[1];
    p[1] = p[2];
    p[2] = t;
    n = -n;
  }
  vec3 nu = normalize(n);
  vec4 cap[3], far_cap[3];
  for (int i = 0; i < 3; ++i) {
    float d = length(p[i] - u_eye);
    // Behind the triangle by more than depth can resolve, so the triangle's own
    // cap never shadows the surface it lies on (a point's own face never shadows it).
    vec3 q = p[i] - nu * (u_offset_rel * d + u_offset_sq * d * d);
    cap[i] = vec4(q, 1.0);
    far_cap[i] = to_infinity(q);
  }
  emit_triangle(cap[0], cap[1], cap[2]);              // faces the light
  emit_triangle(far_cap[0], far_cap[2], far_cap[1]);  // faces away
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3;
    emit_triangle(cap[i], far_cap[i], far_cap[j]);
    emit_triangle(cap[i], far_cap[j], cap[j]);
  }
}
