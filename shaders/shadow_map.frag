// Shadow maps write depth only: the framebuffer has no colour attachment.
void main() {}
