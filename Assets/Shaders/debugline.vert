#version 330 core
// Debug lines: world-space end points, widened into screen-space quads by debugline.geom.
layout(location = 0) in vec3 position;
layout(location = 3) in vec4 colour;

uniform mat4 viewProjMatrix;

out vec4 vertColour;

void main() {
    vertColour = colour;
    gl_Position = viewProjMatrix * vec4(position, 1.0);
}
