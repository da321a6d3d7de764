#pragma once
#include "Vector3.h"

namespace NCL::Maths {
    struct Quaternion;
    struct Matrix4;

    // A 3x3 column-major matrix (see Maths.h): rotations and the upper 3x3 of a model matrix.
    struct Matrix3 {
        float array[9];

        Matrix3();                           // identity
        explicit Matrix3(const float (&elements)[9]);  // column-major elements
        explicit Matrix3(const Quaternion& q);          // rotation of a (unit) quaternion
        explicit Matrix3(const Matrix4& m);             // upper 3x3 of m

        // Rotation by `degrees` about `axis` (normalised here; a zero axis gives identity).
        static Matrix3 Rotation(float degrees, const Vector3& axis);
        static Matrix3 Scale(const Vector3& scale);

        float& operator()(int row, int column) { return array[column * 3 + row]; }
        float operator()(int row, int column) const { return array[column * 3 + row]; }

        Vector3 GetColumn(int column) const;
        Vector3 GetRow(int row) const;
        void SetColumn(int column, const Vector3& v);

        Matrix3 Transposed() const;
        // General inverse by cofactors. A singular matrix (|det| below 1e-30) has none: returns
        // false and leaves `out` untouched.
        bool Inverse(Matrix3& out) const;
        float Determinant() const;

        Vector3 operator*(const Vector3& v) const;
        Matrix3 operator*(const Matrix3& m) const;
    };
}
