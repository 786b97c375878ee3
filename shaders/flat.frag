// Coverage of a line from the distance to its centre: smooth edges without multisampling.
// The same rule as lineCoverage() in src/render/line_mesh.cpp.
in vec4 vColor;
in vec2 vEdge;
out vec4 fragColor;
void main() {
    float cover = vEdge.y > 0.0 ? clamp(vEdge.y + 0.5 - abs(vEdge.x), 0.0, 1.0) : 1.0;
    fragColor = vec4(vColor.rgb, vColor.a * cover);
}
