#pragma once
#include "Maths.h"

namespace NCL::Maths {
    // A 3D vector of floats: positions, directions, half sizes. Plain aggregate of x, y, z so that
    // arrays of it are tightly packed (12 bytes) for vertex buffers.
    struct Vector3 {
        float x = 0.0f;
        float y = 0.0f;
        float z = 0.0f;

        constexpr Vector3() = default;
        constexpr Vector3(float x, float y, float z) : x(x), y(y), z(z) {}

        float Length() const { return std::sqrt(LengthSquared()); }
        constexpr float LengthSquared() const { return x * x + y * y + z * z; }

        // This vector scaled to unit length. A zero (or non-finite) vector has no direction: it is
        // returned unchanged rather than divided by zero; check with Length() where it matters.
        Vector3 Normalised() const {
            const float len = Length();
            return (len > 0.0f && std::isfinite(len)) ? Vector3(x / len, y / len, z / len) : *this;
        }
        void Normalise() { *this = Normalised(); }

        // The largest and smallest components by signed value, not magnitude.
        constexpr float GetMaxElement() const { return x > y ? (x > z ? x : z) : (y > z ? y : z); }
        constexpr float GetMinElement() const { return x < y ? (x < z ? x : z) : (y < z ? y : z); }

        // True when every component is a finite number (no NaN, no infinity).
        bool IsFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }

        static constexpr float Dot(const Vector3& a, const Vector3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
        static constexpr Vector3 Cross(const Vector3& a, const Vector3& b) {
            return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
        }
        static constexpr Vector3 Min(const Vector3& a, const Vector3& b) {
            return {a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z};
        }
        static constexpr Vector3 Max(const Vector3& a, const Vector3& b) {
            return {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z};
        }
        static Vector3 Abs(const Vector3& a) { return {std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)}; }

        constexpr Vector3 operator+(const Vector3& a) const { return {x + a.x, y + a.y, z + a.z}; }
        constexpr Vector3 operator-(const Vector3& a) const { return {x - a.x, y - a.y, z - a.z}; }
        constexpr Vector3 operator-() const { return {-x, -y, -z}; }
        constexpr Vector3 operator*(float s) const { return {x * s, y * s, z * s}; }
        constexpr Vector3 operator/(float s) const { return {x / s, y / s, z / s}; }
        // Component-wise product and quotient.
        constexpr Vector3 operator*(const Vector3& a) const { return {x * a.x, y * a.y, z * a.z}; }
        constexpr Vector3 operator/(const Vector3& a) const { return {x / a.x, y / a.y, z / a.z}; }

        constexpr Vector3& operator+=(const Vector3& a) { x += a.x; y += a.y; z += a.z; return *this; }
        constexpr Vector3& operator-=(const Vector3& a) { x -= a.x; y -= a.y; z -= a.z; return *this; }
        constexpr Vector3& operator*=(float s) { x *= s; y *= s; z *= s; return *this; }
        constexpr Vector3& operator/=(float s) { x /= s; y /= s; z /= s; return *this; }
        constexpr bool operator==(const Vector3&) const = default;

        // Component i (0 = x, 1 = y, 2 = z); i must be in [0, 2].
        float operator[](int i) const { return (&x)[i]; }
        float& operator[](int i) { return (&x)[i]; }
    };

    constexpr Vector3 operator*(float s, const Vector3& v) { return v * s; }
}
