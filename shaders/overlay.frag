// Text: glyph quads over the single-channel coverage atlas (rectangles go through flat.frag).
in vec2 vUv;
in vec4 vColor;
uniform sampler2D uAtlas;
out vec4 fragColor;
void main() { fragColor = vec4(vColor.rgb, vColor.a * texture(uAtlas, vUv).r); }
