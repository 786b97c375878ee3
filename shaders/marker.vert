// Round markers (ticks, the current-h dots) as point sprites.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aSize; // diameter, pixels
layout(location = 3) in float aOutlined;
uniform mat4 uMvp;
uniform vec3 uEye;
uniform float uBackFade;
out vec4 vColor;
out float vSize;
out float vOutlined;
void main() {
    bool behind = dot(aPos, uEye) < dot(aPos, aPos);
    vColor = vec4(aColor.rgb, aColor.a * (behind ? uBackFade : 1.0));
    vSize = aSize;
    vOutlined = aOutlined;
    gl_Position = uMvp * vec4(aPos, 1.0);
    gl_PointSize = aSize;
}
