#include "Matrix4.h"

#include "Matrix3.h"
#include "Quaternion.h"

namespace NCL::Maths {

Matrix4::Matrix4() : array{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1} {}

Matrix4::Matrix4(const float (&elements)[16]) {
    for (int i = 0; i < 16; ++i) {
        array[i] = elements[i];
    }
}

Matrix4::Matrix4(const Matrix3& m) : Matrix4() {
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            (*this)(r, c) = m(r, c);
        }
    }
}

Matrix4::Matrix4(const Quaternion& q) : Matrix4(Matrix3(q)) {}

Matrix4 Matrix4::Translation(const Vector3& t) {
    Matrix4 m;
    m(0, 3) = t.x;
    m(1, 3) = t.y;
    m(2, 3) = t.z;
    return m;
}

Matrix4 Matrix4::Rotation(float degrees, const Vector3& axis) {
    return Matrix4(Matrix3::Rotation(degrees, axis));
}

Matrix4 Matrix4::Scale(const Vector3& s) {
    Matrix4 m;
    m(0, 0) = s.x;
    m(1, 1) = s.y;
    m(2, 2) = s.z;
    return m;
}

Matrix4 Matrix4::Perspective(float znear, float zfar, float aspect, float fov) {
    // gluPerspective; glm::perspectiveRH_NO
    const float tanHalfFov = std::tan(DegreesToRadians(fov) * 0.5f);
    const float depth = zfar - znear;

    Matrix4 m;
    m(0, 0) = 1.0f / (aspect * tanHalfFov);
    m(1, 1) = 1.0f / tanHalfFov;
    m(2, 2) = -(zfar + znear) / depth;
    m(2, 3) = -(2.0f * zfar * znear) / depth;
    m(3, 2) = -1.0f;
    m(3, 3) = 0.0f;
    return m;
}

Matrix4 Matrix4::Orthographic(float left, float right, float bottom, float top, float znear, float zfar) {
    // glOrtho; glm::orthoRH_NO
    Matrix4 m;
    m(0, 0) = 2.0f / (right - left);
    m(1, 1) = 2.0f / (top - bottom);
    m(2, 2) = -2.0f / (zfar - znear);
    m(0, 3) = -(right + left) / (right - left);
    m(1, 3) = -(top + bottom) / (top - bottom);
    m(2, 3) = -(zfar + znear) / (zfar - znear);
    return m;
}

Matrix4 Matrix4::BuildViewMatrix(const Vector3& from, const Vector3& lookingAt, const Vector3& up) {
    // gluLookAt; glm::lookAtRH. Rows are the camera's right, up and back axes.
    const Vector3 f = (lookingAt - from).Normalised();
    const Vector3 s = Vector3::Cross(f, up).Normalised();
    const Vector3 u = Vector3::Cross(s, f);

    Matrix4 m;
    m(0, 0) = s.x;
    m(0, 1) = s.y;
    m(0, 2) = s.z;
    m(1, 0) = u.x;
    m(1, 1) = u.y;
    m(1, 2) = u.z;
    m(2, 0) = -f.x;
    m(2, 1) = -f.y;
    m(2, 2) = -f.z;
    m(0, 3) = -Vector3::Dot(s, from);
    m(1, 3) = -Vector3::Dot(u, from);
    m(2, 3) = Vector3::Dot(f, from);
    return m;
}

Vector4 Matrix4::GetColumn(int column) const {
    return {array[column * 4 + 0], array[column * 4 + 1], array[column * 4 + 2], array[column * 4 + 3]};
}

Vector4 Matrix4::GetRow(int row) const {
    return {array[row], array[4 + row], array[8 + row], array[12 + row]};
}

void Matrix4::SetColumn(int column, const Vector4& v) {
    array[column * 4 + 0] = v.x;
    array[column * 4 + 1] = v.y;
    array[column * 4 + 2] = v.z;
    array[column * 4 + 3] = v.w;
}

Matrix4 Matrix4::Transposed() const {
    Matrix4 t;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            t(r, c) = (*this)(c, r);
        }
    }
    return t;
}

bool Matrix4::Inverse(Matrix4& out) const {
    // MESA GLU gluInvertMatrix: inverse = adj(M) / det(M) by cofactor expansion. As
    // (M^T)^-1 = (M^-1)^T, the same index formulas serve row- and column-major storage.
    const float* m = array;
    float inv[16];

    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] +
             m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] -
             m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] +
             m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] -
              m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];

    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] -
             m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] +
             m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] -
             m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] +
              m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];

    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] +
             m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] -
             m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] +
              m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] -
              m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];

    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] -
             m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] +
             m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] -
              m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] +
              m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];

    const float det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if (!std::isfinite(det) || std::fabs(det) < 1e-30f) {
        return false;
    }
    const float invDet = 1.0f / det;
    for (int i = 0; i < 16; ++i) {
        out.array[i] = inv[i] * invDet;
    }
    return true;
}

Matrix4 Matrix4::Inverse() const {
    Matrix4 out;
    Inverse(out);
    return out;
}

Vector4 Matrix4::operator*(const Vector4& v) const {
    return {
        array[0] * v.x + array[4] * v.y + array[8] * v.z + array[12] * v.w,
        array[1] * v.x + array[5] * v.y + array[9] * v.z + array[13] * v.w,
        array[2] * v.x + array[6] * v.y + array[10] * v.z + array[14] * v.w,
        array[3] * v.x + array[7] * v.y + array[11] * v.z + array[15] * v.w,
    };
}

Vector3 Matrix4::operator*(const Vector3& v) const {
    const Vector4 p = *this * Vector4(v, 1.0f);
    return p.ToVector3() / p.w;
}

Vector3 Matrix4::TransformDirection(const Vector3& v) const {
    return {
        array[0] * v.x + array[4] * v.y + array[8] * v.z,
        array[1] * v.x + array[5] * v.y + array[9] * v.z,
        array[2] * v.x + array[6] * v.y + array[10] * v.z,
    };
}

Matrix4 Matrix4::operator*(const Matrix4& m) const {
    Matrix4 out;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            out(r, c) = (*this)(r, 0) * m(0, c) + (*this)(r, 1) * m(1, c) +
                        (*this)(r, 2) * m(2, c) + (*this)(r, 3) * m(3, c);
        }
    }
    return out;
}

}
