// Shadow maps (docs/contract.md, Light casters and shadows): the scene's depth
// as the light sees it; positions are relative to the scene origin.
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_matrix;  // light clip space: one 2D map, or one cube face

void main() { gl_Position = u_light_matrix * vec4(a_position, 1.0); }
