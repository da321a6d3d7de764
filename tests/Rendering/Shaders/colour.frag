#version 330 core
in vec3 vertexColour;
uniform float brightness;
out vec4 fragColour;

void main() {
    fragColour = vec4(vertexColour * brightness, 1.0);
}
