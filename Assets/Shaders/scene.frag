#version 330 core
// Blinn-Phong with one directional light and a sky/ground ambient term; the light is shadowed
// through a depth map with 3x3 percentage-closer filtering (each tap a bilinear depth compare).
in vec3 worldPos;
in vec3 worldNormal;
in vec2 uv;

uniform vec4 objectColour;
uniform vec3 lightDirection;     // unit vector from the surface towards the light
uniform vec3 lightColour;
uniform vec3 cameraPos;
uniform mat4 shadowMatrix;       // world to shadow-map texture space ([0,1] on every axis)
uniform float shadowTexel;       // 1 / shadow map size
uniform float normalOffset;      // world units along the normal before the shadow lookup
uniform float textureStrength;   // 0: colour only, 1: colour times texture
uniform float worldUVScale;      // > 0: planar world-space UVs (repeats per world unit)

uniform sampler2D diffuseTex;
uniform sampler2DShadow shadowTex;

out vec4 fragColour;

float ShadowFactor(vec3 n, float nDotL) {
    vec3 p = worldPos + n * normalOffset * (1.5 - nDotL);
    vec4 s = shadowMatrix * vec4(p, 1.0);
    if (s.x <= 0.0 || s.x >= 1.0 || s.y <= 0.0 || s.y >= 1.0 || s.z >= 1.0) {
        return 1.0;
    }
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y) {
        for (int x = -1; x <= 1; ++x) {
            lit += texture(shadowTex, vec3(s.xy + vec2(x, y) * shadowTexel, s.z));
        }
    }
    return lit / 9.0;
}

void main() {
    vec3 n = normalize(worldNormal);
    vec3 l = lightDirection;
    vec3 v = normalize(cameraPos - worldPos);
    vec3 h = normalize(l + v);
    float nDotL = max(dot(n, l), 0.0);
    float shadow = nDotL > 0.0 ? ShadowFactor(n, nDotL) : 0.0;

    vec2 texUV = uv;
    if (worldUVScale > 0.0) {
        vec3 a = abs(n);
        texUV = (a.y >= a.x && a.y >= a.z) ? worldPos.xz : (a.x >= a.z ? worldPos.zy : worldPos.xy);
        texUV *= worldUVScale;
    }
    vec3 texel = texture(diffuseTex, texUV).rgb;
    vec3 albedo = objectColour.rgb * mix(vec3(1.0), texel, textureStrength);

    vec3 ambient = mix(vec3(0.22, 0.20, 0.18), vec3(0.34, 0.38, 0.46), n.y * 0.5 + 0.5);
    float specular = nDotL > 0.0 ? pow(max(dot(n, h), 0.0), 48.0) * 0.35 : 0.0;
    vec3 colour = albedo * (ambient + lightColour * nDotL * shadow) + lightColour * specular * shadow;
    fragColour = vec4(clamp(colour, 0.0, 1.0), objectColour.a);
}
