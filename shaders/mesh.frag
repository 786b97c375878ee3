// Two-sided diffuse light plus a head light; uRim > 0 adds a glassy rim (the unit sphere).
#version 330 core
in vec3 vNormal;
in vec3 vColor;
in vec3 vWorld;
uniform vec3 uEye;
uniform vec3 uLightDir; // unit, towards the light
uniform float uAlpha;
uniform float uRim;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(uEye - vWorld);
    float diffuse = max(dot(n, uLightDir), 0.0);
    float head = max(dot(n, v), 0.0);
    vec3 c = vColor * (0.25 + 0.55 * diffuse + 0.30 * head);
    float a = uAlpha;
    if (uRim > 0.0) {
        float r = pow(1.0 - abs(dot(n, v)), 3.0);
        a = uAlpha + uRim * r;
        c = mix(c, vec3(0.70, 0.80, 1.00), 0.5 * r);
    }
    fragColor = vec4(c, a);
}
