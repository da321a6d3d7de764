#pragma once
#include "Vector3.h"
#include "Vector4.h"

namespace NCL::Maths {
    struct Matrix3;
    struct Quaternion;

    // A 4x4 column-major matrix (see Maths.h): model, view and projection transforms.
    struct Matrix4 {
        float array[16];

        Matrix4();                                       // identity
        explicit Matrix4(const float (&elements)[16]);  // column-major elements
        explicit Matrix4(const Matrix3& m);             // m in the upper 3x3, identity elsewhere
        explicit Matrix4(const Quaternion& q);          // rotation of a (unit) quaternion

        static Matrix4 Translation(const Vector3& t);
        // Rotation by `degrees` about `axis` (normalised here; a zero axis gives identity), the
        // same matrix as glm::rotate(mat4(1), radians(degrees), axis).
        static Matrix4 Rotation(float degrees, const Vector3& axis);
        static Matrix4 Scale(const Vector3& s);
        // OpenGL perspective projection; `fov` is the full vertical field of view in degrees,
        // `aspect` width / height. Same matrix as glm::perspective(radians(fov), aspect, znear, zfar).
        static Matrix4 Perspective(float znear, float zfar, float aspect, float fov);
        // OpenGL orthographic projection, argument order of glOrtho / glm::ortho.
        static Matrix4 Orthographic(float left, float right, float bottom, float top, float znear, float zfar);
        // A view matrix looking from `from` towards `lookingAt`; same as glm::lookAt.
        static Matrix4 BuildViewMatrix(const Vector3& from, const Vector3& lookingAt,
                                       const Vector3& up = Vector3(0, 1, 0));

        float& operator()(int row, int column) { return array[column * 4 + row]; }
        float operator()(int row, int column) const { return array[column * 4 + row]; }

        Vector4 GetColumn(int column) const;
        Vector4 GetRow(int row) const;
        void SetColumn(int column, const Vector4& v);
        Vector3 GetPositionVector() const { return {array[12], array[13], array[14]}; }

        Matrix4 Transposed() const;
        // General inverse (cofactor expansion, as MESA's gluInvertMatrix). A singular matrix
        // (|det| below 1e-30) has none: returns false and leaves `out` untouched.
        bool Inverse(Matrix4& out) const;
        // Convenience form: the inverse, or identity for a singular matrix (check with the
        // bool form where singularity is possible).
        Matrix4 Inverse() const;

        Vector4 operator*(const Vector4& v) const;
        // Transforms a POINT (w = 1) and divides by the resulting w, as NCL's Matrix4 does; for
        // affine matrices w stays 1. Use TransformDirection for directions.
        Vector3 operator*(const Vector3& v) const;
        Vector3 TransformDirection(const Vector3& v) const;  // upper 3x3 only (w = 0)
        Matrix4 operator*(const Matrix4& m) const;
    };
}
