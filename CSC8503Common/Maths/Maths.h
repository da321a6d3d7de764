#pragma once
// Conventions for every header in NCL::Maths, stated once:
//  - Right-handed coordinates, +Y up, an object's forward is -Z (as in OpenGL).
//  - Matrices are column-major and multiply column vectors: M * v. Element (row r, column c) is
//    array[c * 4 + r] for Matrix4 and array[c * 3 + r] for Matrix3, the layout glUniformMatrix
//    expects with transpose = GL_FALSE.
//  - Angles are in DEGREES wherever the tutorial uses degrees: Matrix4::Rotation, Matrix3::Rotation,
//    Matrix4::Perspective's field of view, Quaternion::AxisAngleToQuaternion, Euler angles, and
//    the Camera's pitch and yaw.
//  - Clip space is OpenGL's: NDC x, y and z all in [-1, 1], near plane at z = -1.
#include <cmath>

namespace NCL::Maths {
    constexpr float PI = 3.14159265358979323846f;
    constexpr float PI_OVER_360 = PI / 360.0f;

    constexpr float DegreesToRadians(float degrees) { return degrees * (PI / 180.0f); }
    constexpr float RadiansToDegrees(float radians) { return radians * (180.0f / PI); }

    template <typename T>
    constexpr T Clamp(T value, T lo, T hi) { return value < lo ? lo : (value > hi ? hi : value); }
}
