// One segment -> one quad of the given pixel width. Opaque lines get square caps so that the
// joints of a polyline have no notches; translucent ones do not (the overlap would show).
#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 gColor[];
in float gWidth[];
uniform vec2 uViewport; // pixels
out vec4 fColor;
void emitAt(vec4 p, vec2 offsetPx, vec4 color) {
    gl_Position = p + vec4(offsetPx / (0.5 * uViewport) * p.w, 0.0, 0.0);
    fColor = color;
    EmitVertex();
}
void main() {
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    if (p0.w <= 0.0 || p1.w <= 0.0) return; // behind the eye
    vec2 s0 = p0.xy / p0.w * 0.5 * uViewport;
    vec2 s1 = p1.xy / p1.w * 0.5 * uViewport;
    vec2 d = s1 - s0;
    float len = length(d);
    d = len > 1e-4 ? d / len : vec2(1.0, 0.0);
    vec2 n = vec2(-d.y, d.x);
    float w0 = 0.5 * gWidth[0], w1 = 0.5 * gWidth[1];
    float c0 = gColor[0].a > 0.99 ? w0 : 0.0, c1 = gColor[1].a > 0.99 ? w1 : 0.0;
    emitAt(p0, -d * c0 + n * w0, gColor[0]);
    emitAt(p0, -d * c0 - n * w0, gColor[0]);
    emitAt(p1, d * c1 + n * w1, gColor[1]);
    emitAt(p1, d * c1 - n * w1, gColor[1]);
    EndPrimitive();
}
