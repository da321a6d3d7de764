#version 330 core
// Depth is all the shadow pass writes.
void main() {
}
