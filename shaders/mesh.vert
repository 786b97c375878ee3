// Lit, flat-coloured triangles: the model and its ghosts (the sphere: glass.vert).
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
uniform mat4 uModel;
uniform mat4 uViewProj;
out vec3 vNormal;
out vec3 vColor;
out vec3 vWorld;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(uModel) * aNormal; // rotation and uniform scale: normalised per fragment
    vColor = aColor;
    gl_Position = uViewProj * world;
}
