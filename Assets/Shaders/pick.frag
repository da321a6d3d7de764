#version 330 core
// worldID + 1 in RGB (8 bits each, little end in red); 0 is the background.
uniform vec4 pickColour;

out vec4 fragColour;

void main() {
    fragColour = pickColour;
}
