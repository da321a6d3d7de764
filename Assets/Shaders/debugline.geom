#version 330 core
// Turns each line into a quad `lineWidth` pixels wide with square caps (core profiles have no
// wide lines). The line is first clipped to the near plane (z >= -w in clip space) so that an end
// behind the camera does not flip; the quad corners are offset in pixels and moved back to clip
// space, keeping each end's depth (pulled `depthBias` towards the viewer in NDC).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 viewportSize;
uniform float lineWidth;
uniform float depthBias;

in vec4 vertColour[];
out vec4 lineColour;

void main() {
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    vec4 c0 = vertColour[0];
    vec4 c1 = vertColour[1];
    float d0 = p0.z + p0.w;
    float d1 = p1.z + p1.w;
    if (d0 < 0.0 && d1 < 0.0) {
        return;
    }
    if (d0 < 0.0) {
        float t = d0 / (d0 - d1);
        p0 = mix(p0, p1, t);
        c0 = mix(c0, c1, t);
    } else if (d1 < 0.0) {
        float t = d1 / (d1 - d0);
        p1 = mix(p1, p0, t);
        c1 = mix(c1, c0, t);
    }
    p0.w = max(p0.w, 1e-6);
    p1.w = max(p1.w, 1e-6);
    vec3 n0 = p0.xyz / p0.w;
    vec3 n1 = p1.xyz / p1.w;
    vec2 s0 = n0.xy * 0.5 * viewportSize;
    vec2 s1 = n1.xy * 0.5 * viewportSize;
    vec2 dir = s1 - s0;
    float len = length(dir);
    dir = len > 1e-4 ? dir / len : vec2(1.0, 0.0);
    vec2 side = vec2(-dir.y, dir.x) * (0.5 * lineWidth);
    vec2 cap = dir * (0.5 * lineWidth);
    vec2 toNDC = 2.0 / viewportSize;

    vec2 corners[4] = vec2[4](s0 - cap + side, s0 - cap - side, s1 + cap + side, s1 + cap - side);
    for (int i = 0; i < 4; ++i) {
        bool first = i < 2;
        vec3 n = first ? n0 : n1;
        float w = first ? p0.w : p1.w;
        lineColour = first ? c0 : c1;
        gl_Position = vec4(corners[i] * toNDC * w, (n.z - depthBias) * w, w);
        EmitVertex();
    }
    EndPrimitive();
}
