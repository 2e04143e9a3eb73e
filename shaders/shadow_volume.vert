// Shadow volumes (docs/contract.md, Light casters and shadows): positions,
// relative to the scene origin, pass through to the extrusion.
layout(location = 0) in vec3 a_position;
out vec3 g_position;

void main() { g_position = a_position; }
