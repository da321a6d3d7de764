#include "Plane.h"

#include <limits>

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
    // Coordinates of magnitude up to m are known to eps m, which moves ab x ac by up to about
    // sqrt(3) eps m (|ab| + |ac|); a cross product within 4 eps m (|ab| + |ac|) is that rounding
    // alone, and the points are collinear as far as floats can tell.
    const float m = Vector3::Max(Vector3::Max(Vector3::Abs(a), Vector3::Abs(b)), Vector3::Abs(c)).GetMaxElement();
    const float noise = 4.0f * std::numeric_limits<float>::epsilon() * m * (ab.Length() + ac.Length());
    if (!(n.Length() > noise)) {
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
