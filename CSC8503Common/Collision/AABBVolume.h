#pragma once
#include "CollisionVolume.h"

namespace NCL::CSC8503 {
    // An axis-aligned box at the pose's position (orientation ignored); half dimensions >= 0.
    class AABBVolume : public CollisionVolume {
    public:
        explicit AABBVolume(const Maths::Vector3& halfDims) : CollisionVolume(VolumeType::AABB), halfSizes(halfDims) {}
        const Maths::Vector3& GetHalfDimensions() const { return halfSizes; }

        bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside = false) const override;
        bool LocalBounds(VolumeBounds& out) const override;
        bool WorldBounds(const Pose& pose, VolumeBounds& out) const override;  // unrotated
        PlainShape MakePlainShape(const Pose& pose) const override;
        void Describe(VolumeWriter& out) const override;  // "halfDimensions"
        VolumeDrawing Drawing() const override;           // the unit cube, scaled, never rotated

    protected:
        Maths::Vector3 halfSizes;
    };
}
