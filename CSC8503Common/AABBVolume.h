#pragma once
#include "CollisionVolume.h"
#include "Maths/Vector3.h"

namespace NCL {
    // An axis-aligned box centred on the object's world position; the object's orientation is
    // ignored (the box never rotates). Half dimensions are the distances from the centre to each
    // face and must be >= 0.
    class AABBVolume : public CollisionVolume {
    public:
        explicit AABBVolume(const Maths::Vector3& halfDims) : CollisionVolume(VolumeType::AABB), halfSizes(halfDims) {}
        const Maths::Vector3& GetHalfDimensions() const { return halfSizes; }

    protected:
        Maths::Vector3 halfSizes;
    };
}
