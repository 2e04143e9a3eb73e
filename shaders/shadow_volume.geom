// One closed shadow volume per triangle (docs/contract.md, Light casters and
// shadows): the triangle turned to face the light, moved behind itself by a
// depth-resolution offset, its copy projected to infinity (w = 0) away from the
// light, and the three sides between them, all wound outward. Per-triangle
// volumes need no adjacency, so open and non-manifold meshes work; counted
// z-fail (with depth clamping) they also work with the eye inside a volume.
// PV_ADJACENCY: the input carries each edge's neighbour (GL_TRIANGLES_ADJACENCY);
// the side over an edge shared with a neighbour that faces the light the same
// way is left out, because the neighbour's side over it is the same quad wound
// the other way: the two would cancel in the count. Only silhouette and open
// edges then get sides, which is what keeps the fill rate down.
#if PV_ADJACENCY
layout(triangles_adjacency) in;
#else
layout(triangles) in;
#endif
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
vec3 to_light(vec3 p) { return u_directional != 0 ? -u_light_direction : u_light_position - p; }

void emit_triangle(vec4 a, vec4 b, vec4 c) {
  gl_Position = u_view_projection * a;
  EmitVertex();
  gl_Position = u_view_projection * b;
  EmitVertex();
  gl_Position = u_view_projection * c;
  EmitVertex();
  EndPrimitive();
}

// Which side of triangle (a, b, c) the light is on: +1, -1, or 0 in its plane.
float facing(vec3 a, vec3 b, vec3 c) { return sign(dot(cross(b - a, c - a), to_light(a))); }

void main() {
#if PV_ADJACENCY
  vec3 p[3] = vec3[3](g_position[0], g_position[2], g_position[4]);
  vec3 across[3] = vec3[3](g_position[1], g_position[3], g_position[5]);  // opposite vertex over edge i -> i+1
#else
  vec3 p[3] = vec3[3](g_position[0], g_position[1], g_position[2]);
#endif
  vec3 n = cross(p[1] - p[0], p[2] - p[0]);
  float side = facing(p[0], p[1], p[2]);
  if (side == 0.0 || dot(n, n) == 0.0) return;  // the light in the triangle's plane: no volume
  bool edge_side[3] = bool[3](true, true, true);  // edge i -> i+1 of the input winding gets a side
#if PV_ADJACENCY
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3;
    bool open = across[i] == p[i];  // no neighbour (the index repeats the edge's first vertex)
    edge_side[i] = open || facing(p[j], p[i], across[i]) != side;
  }
#endif
  // Cap order: the input winding, or reversed so that the cap faces the light.
  int order[3] = side > 0.0 ? int[3](0, 1, 2) : int[3](0, 2, 1);
  // The side over cap edge k -> k+1: the input edge it is (reversed when flipped).
  bool cap_side[3] = side > 0.0 ? bool[3](edge_side[0], edge_side[1], edge_side[2])
                                : bool[3](edge_side[2], edge_side[1], edge_side[0]);
  vec3 nu = normalize(n) * side;  // towards the light
  vec4 cap[3], far_cap[3];
  for (int k = 0; k < 3; ++k) {
    vec3 pk = p[order[k]];
    float d = length(pk - u_eye);
    // Behind the triangle by more than depth can resolve, so the triangle's own
    // cap never shadows the surface it lies on (a point's own face never shadows it).
    vec3 q = pk - nu * (u_offset_rel * d + u_offset_sq * d * d);
    cap[k] = vec4(q, 1.0);
    far_cap[k] = to_infinity(q);
  }
  emit_triangle(cap[0], cap[1], cap[2]);              // faces the light
  emit_triangle(far_cap[0], far_cap[2], far_cap[1]);  // faces away
  for (int k = 0; k < 3; ++k) {
    if (!cap_side[k]) continue;
    int m = (k + 1) % 3;
    emit_triangle(cap[k], far_cap[k], far_cap[m]);
    emit_triangle(cap[k], far_cap[m], cap[m]);
  }
}
