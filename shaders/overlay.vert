// Glyph quads of the 2D layer's text, in pixels (origin top-left), sampled from the font atlas
// by overlay.frag; the layer's rectangles, lines and markers go through flat.* and marker.*.
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec2 aUv; // in the atlas
layout(location = 2) in vec4 aColor;
uniform mat4 uOrtho;
out vec2 vUv;
out vec4 vColor;
void main() {
    vUv = aUv;
    vColor = aColor;
    gl_Position = uOrtho * vec4(aPos, 0.0, 1.0);
}
