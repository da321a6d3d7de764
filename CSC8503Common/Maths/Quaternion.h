#pragma once
#include "Vector3.h"

namespace NCL::Maths {
    struct Matrix3;
    struct Matrix4;

    // A rotation quaternion (x, y, z vector part, w scalar part). Rotations expect unit length;
    // the constructors that build rotations return unit quaternions.
    struct Quaternion {
        float x = 0.0f;
        float y = 0.0f;
        float z = 0.0f;
        float w = 1.0f;

        constexpr Quaternion() = default;  // identity
        constexpr Quaternion(float x, float y, float z, float w) : x(x), y(y), z(z), w(w) {}
        constexpr Quaternion(const Vector3& v, float w) : x(v.x), y(v.y), z(v.z), w(w) {}
        // The rotation of an orthonormal matrix (Shoemake's method); the upper 3x3 is used.
        explicit Quaternion(const Matrix3& m);
        explicit Quaternion(const Matrix4& m);

        // Rotation by `degrees` about `axis` (normalised here; zero axis gives identity).
        static Quaternion AxisAngleToQuaternion(const Vector3& axis, float degrees);
        // Euler angles in degrees: the rotation Ry(yaw) * Rx(pitch) * Rz(roll), i.e. roll about Z
        // first, then pitch about X, then yaw about Y, the order the Camera uses for pitch and yaw.
        static Quaternion EulerAnglesToQuaternion(float pitch, float yaw, float roll);
        // Inverse of EulerAnglesToQuaternion: (pitch, yaw, roll) in degrees, pitch in [-90, 90].
        Vector3 ToEuler() const;

        static constexpr float Dot(const Quaternion& a, const Quaternion& b) {
            return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
        }
        // The inverse rotation of a unit quaternion.
        constexpr Quaternion Conjugate() const { return {-x, -y, -z, w}; }
        float Length() const;
        Quaternion Normalised() const;  // identity for a zero quaternion
        void Normalise() { *this = Normalised(); }

        Matrix3 ToMatrix3() const;
        Matrix4 ToMatrix4() const;

        // Hamilton product: (a * b) rotates by b first, then by a.
        Quaternion operator*(const Quaternion& b) const;
        // Rotates v by this (unit) quaternion: q v q*.
        Vector3 operator*(const Vector3& v) const;
        constexpr bool operator==(const Quaternion&) const = default;
    };
}
