#pragma once
#include "Vector3.h"

namespace NCL::Maths {
    // A 4D vector of floats: homogeneous positions (w = 1), directions (w = 0), RGBA colours.
    struct Vector4 {
        float x = 0.0f;
        float y = 0.0f;
        float z = 0.0f;
        float w = 0.0f;

        constexpr Vector4() = default;
        constexpr Vector4(float x, float y, float z, float w) : x(x), y(y), z(z), w(w) {}
        constexpr Vector4(const Vector3& v, float w) : x(v.x), y(v.y), z(v.z), w(w) {}

        constexpr Vector3 ToVector3() const { return {x, y, z}; }
        float Length() const { return std::sqrt(x * x + y * y + z * z + w * w); }
        static constexpr float Dot(const Vector4& a, const Vector4& b) {
            return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
        }

        constexpr Vector4 operator+(const Vector4& a) const { return {x + a.x, y + a.y, z + a.z, w + a.w}; }
        constexpr Vector4 operator-(const Vector4& a) const { return {x - a.x, y - a.y, z - a.z, w - a.w}; }
        constexpr Vector4 operator*(float s) const { return {x * s, y * s, z * s, w * s}; }
        constexpr Vector4 operator/(float s) const { return {x / s, y / s, z / s, w / s}; }
        constexpr bool operator==(const Vector4&) const = default;

        // Component i (0 = x ... 3 = w); i must be in [0, 3].
        float operator[](int i) const { return (&x)[i]; }
        float& operator[](int i) { return (&x)[i]; }
    };
}
