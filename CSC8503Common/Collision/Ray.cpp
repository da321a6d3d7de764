#include "Ray.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;

Ray::Ray(const Vector3& pos, const Vector3& dir) : position(pos), direction(dir) {
    const float length = dir.Length();
    valid = pos.IsFinite() && dir.IsFinite() && length > 0.0f && std::isfinite(length);
    if (valid) {
        direction = dir / length;
        // A denormal-sized input can overflow 1/length into a non-unit result; reject it.
        valid = direction.IsFinite() && std::fabs(direction.Length() - 1.0f) < 1e-5f;
    }
}
