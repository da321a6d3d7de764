#version 330 core
// Screen-space overlay (text, cursor): positions in pixels, (0, 0) top-left.
layout(location = 0) in vec2 position;
layout(location = 3) in vec4 colour;

uniform mat4 projMatrix;

out vec4 vertColour;

void main() {
    vertColour = colour;
    gl_Position = projMatrix * vec4(position, 0.0, 1.0);
}
