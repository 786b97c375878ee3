// Wide lines: each segment becomes a screen-space quad in line.geom.
#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aWidth; // pixels
layout(location = 3) in float aFade;  // alpha factor on the far side of the unit sphere
uniform mat4 uMvp;
uniform vec3 uEye;
out vec4 gColor;
out float gWidth;
void main() {
    // A point x of a sphere about the origin faces the eye when dot(x, eye - x) > 0.
    bool behind = aFade < 1.0 && dot(aPos, uEye) < dot(aPos, aPos);
    gColor = vec4(aColor.rgb, aColor.a * (behind ? aFade : 1.0));
    gWidth = aWidth;
    gl_Position = uMvp * vec4(aPos, 1.0);
}
