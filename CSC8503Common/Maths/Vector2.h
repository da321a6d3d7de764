#pragma once
#include "Maths.h"

namespace NCL::Maths {
    // A 2D vector of floats: screen positions, mouse pixels, window sizes.
    struct Vector2 {
        float x = 0.0f;
        float y = 0.0f;

        constexpr Vector2() = default;
        constexpr Vector2(float x, float y) : x(x), y(y) {}

        float Length() const { return std::sqrt(x * x + y * y); }
        constexpr float LengthSquared() const { return x * x + y * y; }

        constexpr Vector2 operator+(const Vector2& a) const { return {x + a.x, y + a.y}; }
        constexpr Vector2 operator-(const Vector2& a) const { return {x - a.x, y - a.y}; }
        constexpr Vector2 operator*(float s) const { return {x * s, y * s}; }
        constexpr Vector2 operator/(float s) const { return {x / s, y / s}; }
        constexpr bool operator==(const Vector2&) const = default;

        // Component i (0 = x, 1 = y); i must be 0 or 1.
        float operator[](int i) const { return (&x)[i]; }
        float& operator[](int i) { return (&x)[i]; }
    };
}
