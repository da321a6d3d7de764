#include "Quaternion.h"

#include "Matrix3.h"
#include "Matrix4.h"

namespace NCL::Maths {

Quaternion::Quaternion(const Matrix3& m) {
    // Shoemake, "Quaternion Calculus and Fast Animation" (SIGGRAPH 1987): take the root of the
    // largest of 4w^2 = 1 + trace, 4x^2 = 1 + m00 - m11 - m22, ... for numerical stability.
    const float trace = m(0, 0) + m(1, 1) + m(2, 2);
    if (trace > 0.0f) {
        const float s = 0.5f / std::sqrt(trace + 1.0f);
        w = 0.25f / s;
        x = (m(2, 1) - m(1, 2)) * s;
        y = (m(0, 2) - m(2, 0)) * s;
        z = (m(1, 0) - m(0, 1)) * s;
    } else if (m(0, 0) > m(1, 1) && m(0, 0) > m(2, 2)) {
        const float s = 0.5f / std::sqrt(1.0f + m(0, 0) - m(1, 1) - m(2, 2));
        w = (m(2, 1) - m(1, 2)) * s;
        x = 0.25f / s;
        y = (m(0, 1) + m(1, 0)) * s;
        z = (m(0, 2) + m(2, 0)) * s;
    } else if (m(1, 1) > m(2, 2)) {
        const float s = 0.5f / std::sqrt(1.0f + m(1, 1) - m(0, 0) - m(2, 2));
        w = (m(0, 2) - m(2, 0)) * s;
        x = (m(0, 1) + m(1, 0)) * s;
        y = 0.25f / s;
        z = (m(1, 2) + m(2, 1)) * s;
    } else {
        const float s = 0.5f / std::sqrt(1.0f + m(2, 2) - m(0, 0) - m(1, 1));
        w = (m(1, 0) - m(0, 1)) * s;
        x = (m(0, 2) + m(2, 0)) * s;
        y = (m(1, 2) + m(2, 1)) * s;
        z = 0.25f / s;
    }
    Normalise();
}

Quaternion::Quaternion(const Matrix4& m) : Quaternion(Matrix3(m)) {}

Quaternion Quaternion::AxisAngleToQuaternion(const Vector3& axis, float degrees) {
    const float len = axis.Length();
    if (!(len > 0.0f) || !std::isfinite(len)) {
        return {};
    }
    const float half = DegreesToRadians(degrees) * 0.5f;
    return {axis * (std::sin(half) / len), std::cos(half)};
}

Quaternion Quaternion::EulerAnglesToQuaternion(float pitch, float yaw, float roll) {
    return AxisAngleToQuaternion({0, 1, 0}, yaw) *
           AxisAngleToQuaternion({1, 0, 0}, pitch) *
           AxisAngleToQuaternion({0, 0, 1}, roll);
}

Vector3 Quaternion::ToEuler() const {
    // R = Ry(yaw) Rx(pitch) Rz(roll) has m12 = -sin(pitch), (m10, m11) = cos(pitch) (sin, cos)(roll).
    // Yaw is then read from R Rz(-roll) = Ry(yaw) Rx(pitch), whose (m00, m20) = (cos, -sin)(yaw), so
    // that near gimbal lock (cos(pitch) -> 0) the yaw absorbs whatever roll was read; at the lock
    // itself (cos(pitch) at rounding level) roll is taken as 0 and the whole turn is yaw.
    const Matrix3 m = ToMatrix3();
    const float cosPitch = std::sqrt(m(1, 0) * m(1, 0) + m(1, 1) * m(1, 1));
    const float pitch = std::atan2(-m(1, 2), cosPitch);
    const float roll = cosPitch > 1e-6f ? std::atan2(m(1, 0), m(1, 1)) : 0.0f;

    const float cr = std::cos(roll);
    const float sr = std::sin(roll);
    const float yaw = std::atan2(sr * m(2, 1) - cr * m(2, 0), cr * m(0, 0) - sr * m(0, 1));

    return {RadiansToDegrees(pitch), RadiansToDegrees(yaw), RadiansToDegrees(roll)};
}

float Quaternion::Length() const {
    return std::sqrt(Dot(*this, *this));
}

Quaternion Quaternion::Normalised() const {
    const float len = Length();
    if (!(len > 0.0f) || !std::isfinite(len)) {
        return {};
    }
    return {x / len, y / len, z / len, w / len};
}

Matrix3 Quaternion::ToMatrix3() const {
    return Matrix3(*this);
}

Matrix4 Quaternion::ToMatrix4() const {
    return Matrix4(*this);
}

Quaternion Quaternion::operator*(const Quaternion& b) const {
    // (v1, w1)(v2, w2) = (w1 v2 + w2 v1 + v1 x v2, w1 w2 - v1 . v2)
    return {
        w * b.x + x * b.w + y * b.z - z * b.y,
        w * b.y - x * b.z + y * b.w + z * b.x,
        w * b.z + x * b.y - y * b.x + z * b.w,
        w * b.w - x * b.x - y * b.y - z * b.z,
    };
}

Vector3 Quaternion::operator*(const Vector3& v) const {
    // q v q* = v + w t + u x t, with u = (x, y, z) and t = 2 u x v
    const Vector3 u(x, y, z);
    const Vector3 t = Vector3::Cross(u, v) * 2.0f;
    return v + t * w + Vector3::Cross(u, t);
}

}
