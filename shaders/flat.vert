// Lines (quads built on the CPU, src/render/line_mesh.cpp) and filled rectangles, already in
// clip space.
layout(location = 0) in vec4 aClip;
layout(location = 1) in vec4 aColor;
layout(location = 2) in vec2 aEdge; // x: signed distance from the centre line (px); y: half width (px), 0 for fills
out vec4 vColor;
out vec2 vEdge;
void main() {
    vColor = aColor;
    vEdge = aEdge;
    gl_Position = aClip;
}
