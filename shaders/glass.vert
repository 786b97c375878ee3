// The translucent unit sphere: the cap the eye sees (src/render/renderer.cpp, sphereCapMesh),
// turned to face the eye and lit per vertex. The cap is fine enough that interpolated light
// matches per-fragment light, and the fragment shader then costs next to nothing (the sphere
// covers a third of the image, and llvmpipe shades every pixel on the CPU). Same light as
// mesh.frag, plus a glassy rim.
layout(location = 0) in vec3 aCap; // (cos phi, sin phi, t): t = 0 at the centre, 1 on the silhouette
uniform mat4 uViewProj;
uniform mat3 uCapFrame;  // columns u, v, w: w is the unit vector towards the eye
uniform float uThetaMax; // angle from w to the silhouette, acos(1 / |eye|)
uniform vec3 uEye;
uniform vec3 uLightDir; // unit, towards the light
uniform float uAlpha;
uniform float uRim;
uniform vec3 uGlass;    // the theme's tint (render/palette.hpp), and its rim's
uniform vec3 uRimColor;
out vec4 vColor;
void main() {
    float th = aCap.z * uThetaMax;
    vec3 n = uCapFrame * vec3(sin(th) * aCap.xy, cos(th)); // on the unit sphere: position = normal
    vec3 v = normalize(uEye - n);
    float nv = dot(n, v);
    float diffuse = max(dot(n, uLightDir), 0.0);
    vec3 c = uGlass * (0.25 + 0.55 * diffuse + 0.30 * max(nv, 0.0));
    float t = 1.0 - clamp(nv, 0.0, 1.0);
    float r = t * t * t;
    vColor = vec4(mix(c, uRimColor, 0.5 * r), uAlpha + uRim * r);
    gl_Position = uViewProj * vec4(n, 1.0);
}
