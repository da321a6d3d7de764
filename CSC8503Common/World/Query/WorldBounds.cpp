#include "WorldBounds.h"

#include "CollisionVolume.h"
#include "GameObject.h"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    constexpr float BoxGrowth = WorldBoundsGrowth;
    constexpr float AbsoluteFloor = WorldBoundsFloor;

    bool Finite(const Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}

BoundsKind NCL::CSC8503::ObjectWorldBox(const GameObject& o, BVHBox& box) {
    const CollisionVolume* v = o.GetBoundingVolume();
    if (!v) {
        return BoundsKind::Empty;
    }
    VolumeBounds b;
    if (!v->WorldBounds(o.GetConstTransform(), b)) {
        return BoundsKind::Unbounded;
    }
    const Vector3& c = b.centre;
    const Vector3& e = b.halfExtents;
    if (!Finite(c) || !Finite(e)) {
        return BoundsKind::Unbounded;
    }
    const float magnitude = std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)}) + std::max({e.x, e.y, e.z});
    const float grow = BoxGrowth * magnitude + AbsoluteFloor;
    for (int a = 0; a < 3; ++a) {
        box.min[a] = (c[a] - e[a]) - grow;
        box.max[a] = (c[a] + e[a]) + grow;
    }
    if (!std::isfinite(box.min[0] + box.min[1] + box.min[2] + box.max[0] + box.max[1] + box.max[2])) {
        return BoundsKind::Unbounded;
    }
    return BoundsKind::Finite;
}
