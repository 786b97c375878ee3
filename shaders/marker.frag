// A disc with a one-pixel soft edge; outlined markers get a white ring and a dark border.
in vec4 vColor;
in float vSize;
in float vOutlined;
out vec4 fragColor;
void main() {
    vec2 c = gl_PointCoord * 2.0 - 1.0;
    float r = length(c);
    float px = 2.0 / max(vSize, 1.0); // one pixel in units of the radius
    float cover = 1.0 - smoothstep(1.0 - px, 1.0, r);
    if (cover <= 0.0) discard;
    vec3 col = vColor.rgb;
    if (vOutlined > 0.5) {
        if (r > 1.0 - 1.2 * px) col = vec3(0.05);
        else if (r > 1.0 - 2.8 * px) col = vec3(1.0);
    }
    fragColor = vec4(col, vColor.a * cover);
}
