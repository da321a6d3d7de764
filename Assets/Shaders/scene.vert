#version 330 core
// Lit scene pass: world-space position and normal for Blinn-Phong, light-space position for the
// shadow map lookup.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texCoord;

uniform mat4 modelMatrix;
uniform mat4 normalMatrix;   // inverse transpose of modelMatrix (upper 3x3 used)
uniform mat4 viewProjMatrix;

out vec3 worldPos;
out vec3 worldNormal;
out vec2 uv;

void main() {
    vec4 world = modelMatrix * vec4(position, 1.0);
    worldPos = world.xyz;
    worldNormal = mat3(normalMatrix) * normal;
    uv = texCoord;
    gl_Position = viewProjMatrix * world;
}
