#version 330 core
// Depth-only pass from the light.
layout(location = 0) in vec3 position;

uniform mat4 modelMatrix;
uniform mat4 lightViewProjMatrix;

void main() {
    gl_Position = lightViewProjMatrix * modelMatrix * vec4(position, 1.0);
}
