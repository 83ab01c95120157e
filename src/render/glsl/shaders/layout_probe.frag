// The layout test's program (tests/render/gpu_layout_gltest.cpp): both parameter blocks,
// every member active (std140 keeps them all), so the driver reports each one's offset.
out vec4 colour;
void main() { colour = vec4(float(P.pattern) + F.aspect); }
