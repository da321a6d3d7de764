#version 330 core
in vec3 vertexColour;
out vec4 fragColour;

void main() {
    fragColour = vec4(vertexColor, 1.0);
}
