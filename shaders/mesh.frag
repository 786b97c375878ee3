// Two-sided diffuse light plus a head light: the model and its ghosts.
in vec3 vNormal;
in vec3 vColor;
in vec3 vWorld;
uniform vec3 uEye;
uniform vec3 uLightDir; // unit, towards the light
uniform float uAlpha;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(uEye - vWorld);
    float diffuse = max(dot(n, uLightDir), 0.0);
    float head = max(dot(n, v), 0.0);
    fragColor = vec4(vColor * (0.25 + 0.55 * diffuse + 0.30 * head), uAlpha);
}
