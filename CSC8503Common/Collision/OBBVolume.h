#pragma once
#include "CollisionVolume.h"

namespace NCL::CSC8503 {
    // A box at the pose, turned by its orientation; half dimensions along its axes, >= 0.
    class OBBVolume : public CollisionVolume {
    public:
        explicit OBBVolume(const Maths::Vector3& halfDims) : CollisionVolume(VolumeType::OBB), halfSizes(halfDims) {}
        const Maths::Vector3& GetHalfDimensions() const { return halfSizes; }

        bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside = false) const override;
        bool LocalBounds(VolumeBounds& out) const override;
        PlainShape MakePlainShape(const Pose& pose) const override;
        void Describe(VolumeWriter& out) const override;  // "halfDimensions"
        VolumeDrawing Drawing() const override;           // the unit cube, scaled and rotated

    protected:
        Maths::Vector3 halfSizes;
    };
}
