#pragma once
#include "CollisionVolume.h"

namespace NCL {
    // A capsule centred on the object's world position, its axis along the object's local +Y:
    // every point within `radius` of the segment from (0, -h, 0) to (0, +h, 0) in local space,
    // where h = halfHeight - radius. `halfHeight` is centre to tip and includes the cap, so the
    // capsule is 2 * halfHeight tall; it must be >= radius >= 0 (a capsule with halfHeight ==
    // radius is a sphere).
    class CapsuleVolume : public CollisionVolume {
    public:
        CapsuleVolume(float halfHeight, float radius)
            : CollisionVolume(VolumeType::Capsule), halfHeight(halfHeight), radius(radius) {}
        float GetHalfHeight() const { return halfHeight; }
        float GetRadius() const { return radius; }
        // Half length of the inner segment, halfHeight - radius (never negative).
        float GetSegmentHalfLength() const { return halfHeight > radius ? halfHeight - radius : 0.0f; }

    protected:
        float halfHeight;
        float radius;
    };
}
