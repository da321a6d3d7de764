#include "Plane.h"

namespace NCL::Maths {

Plane::Plane(const Vector3& normal, float distance) {
    const float len = normal.Length();
    if (len > 0.0f && std::isfinite(len)) {
        this->normal = normal / len;
        this->distance = distance / len;
    } else {
        this->normal = Vector3(0.0f, 0.0f, 0.0f);
        this->distance = distance;
    }
}

Plane Plane::PlaneFromTri(const Vector3& a, const Vector3& b, const Vector3& c) {
    const Vector3 ab = b - a;
    const Vector3 ac = c - a;
    const Vector3 n = Vector3::Cross(ab, ac);
    // |ab x ac| = |ab| |ac| sin(angle at a): collinear when the sine is below 1e-6
    if (n.LengthSquared() <= 1e-12f * ab.LengthSquared() * ac.LengthSquared()) {
        return Plane(Vector3(0.0f, 0.0f, 0.0f), 0.0f);
    }
    return PlaneFromPointNormal(a, n);
}

Plane Plane::PlaneFromPointNormal(const Vector3& point, const Vector3& normal) {
    return Plane(normal, -Vector3::Dot(normal, point));
}

bool Plane::IsValid() const {
    return normal.IsFinite() && std::isfinite(distance) && std::fabs(normal.LengthSquared() - 1.0f) < 1e-4f;
}

}
