#pragma once
#include "CollisionVolume.h"
#include "Maths/Vector3.h"

namespace NCL {
    // A box centred on the object's world position and rotated by its world orientation. Half
    // dimensions are along the object's local axes and must be >= 0.
    class OBBVolume : public CollisionVolume {
    public:
        explicit OBBVolume(const Maths::Vector3& halfDims) : CollisionVolume(VolumeType::OBB), halfSizes(halfDims) {}
        const Maths::Vector3& GetHalfDimensions() const { return halfSizes; }

    protected:
        Maths::Vector3 halfSizes;
    };
}
