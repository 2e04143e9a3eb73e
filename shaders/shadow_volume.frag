// Shadow volumes write only the stencil; the colour is masked off.
out vec4 frag_color;

void main() { frag_color = vec4(0.0); }
