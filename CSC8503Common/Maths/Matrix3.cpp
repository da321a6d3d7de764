#include "Matrix3.h"

#include "Matrix4.h"
#include "Quaternion.h"

namespace NCL::Maths {

Matrix3::Matrix3() : array{1, 0, 0, 0, 1, 0, 0, 0, 1} {}

Matrix3::Matrix3(const float (&elements)[9]) {
    for (int i = 0; i < 9; ++i) {
        array[i] = elements[i];
    }
}

Matrix3::Matrix3(const Quaternion& q) {
    const float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;

    (*this)(0, 0) = 1.0f - 2.0f * (yy + zz);
    (*this)(0, 1) = 2.0f * (xy - wz);
    (*this)(0, 2) = 2.0f * (xz + wy);

    (*this)(1, 0) = 2.0f * (xy + wz);
    (*this)(1, 1) = 1.0f - 2.0f * (xx + zz);
    (*this)(1, 2) = 2.0f * (yz - wx);

    (*this)(2, 0) = 2.0f * (xz - wy);
    (*this)(2, 1) = 2.0f * (yz + wx);
    (*this)(2, 2) = 1.0f - 2.0f * (xx + yy);
}

Matrix3::Matrix3(const Matrix4& m) {
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            (*this)(r, c) = m(r, c);
        }
    }
}

Matrix3 Matrix3::Rotation(float degrees, const Vector3& axis) {
    const float len = axis.Length();
    if (!(len > 0.0f) || !std::isfinite(len)) {
        return Matrix3();
    }
    const Vector3 n = axis / len;
    const float radians = DegreesToRadians(degrees);
    const float c = std::cos(radians);
    const float s = std::sin(radians);
    const Vector3 t = n * (1.0f - c);

    // Rodrigues: R = c I + (1 - c) n n^T + s [n]x
    Matrix3 m;
    m(0, 0) = c + t.x * n.x;
    m(1, 0) = t.x * n.y + s * n.z;
    m(2, 0) = t.x * n.z - s * n.y;

    m(0, 1) = t.y * n.x - s * n.z;
    m(1, 1) = c + t.y * n.y;
    m(2, 1) = t.y * n.z + s * n.x;

    m(0, 2) = t.z * n.x + s * n.y;
    m(1, 2) = t.z * n.y - s * n.x;
    m(2, 2) = c + t.z * n.z;
    return m;
}

Matrix3 Matrix3::Scale(const Vector3& scale) {
    Matrix3 m;
    m(0, 0) = scale.x;
    m(1, 1) = scale.y;
    m(2, 2) = scale.z;
    return m;
}

Vector3 Matrix3::GetColumn(int column) const {
    return {array[column * 3 + 0], array[column * 3 + 1], array[column * 3 + 2]};
}

Vector3 Matrix3::GetRow(int row) const {
    return {array[row], array[3 + row], array[6 + row]};
}

void Matrix3::SetColumn(int column, const Vector3& v) {
    array[column * 3 + 0] = v.x;
    array[column * 3 + 1] = v.y;
    array[column * 3 + 2] = v.z;
}

Matrix3 Matrix3::Transposed() const {
    Matrix3 t;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            t(r, c) = (*this)(c, r);
        }
    }
    return t;
}

float Matrix3::Determinant() const {
    const Matrix3& m = *this;
    return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
           m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
           m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

bool Matrix3::Inverse(Matrix3& out) const {
    const Matrix3& m = *this;

    // inverse = adj(M) / det(M), adj(M)(r, c) = cofactor(c, r)
    Matrix3 adj;
    adj(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
    adj(0, 1) = m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2);
    adj(0, 2) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);

    adj(1, 0) = m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2);
    adj(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0);
    adj(1, 2) = m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2);

    adj(2, 0) = m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0);
    adj(2, 1) = m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1);
    adj(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);

    const float det = m(0, 0) * adj(0, 0) + m(0, 1) * adj(1, 0) + m(0, 2) * adj(2, 0);
    if (!std::isfinite(det) || std::fabs(det) < 1e-30f) {
        return false;
    }
    const float invDet = 1.0f / det;
    for (float& e : adj.array) {
        e *= invDet;
    }
    out = adj;
    return true;
}

Vector3 Matrix3::operator*(const Vector3& v) const {
    return {
        array[0] * v.x + array[3] * v.y + array[6] * v.z,
        array[1] * v.x + array[4] * v.y + array[7] * v.z,
        array[2] * v.x + array[5] * v.y + array[8] * v.z,
    };
}

Matrix3 Matrix3::operator*(const Matrix3& m) const {
    Matrix3 out;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            out(r, c) = (*this)(r, 0) * m(0, c) + (*this)(r, 1) * m(1, c) + (*this)(r, 2) * m(2, c);
        }
    }
    return out;
}

}
