#pragma once
#include "CollisionVolume.h"

namespace NCL::CSC8503 {
    // Points within `radius` of the local segment (0, +-(halfHeight - radius), 0), axis along the
    // pose's +Y. `halfHeight` is centre to tip (2 * halfHeight tall), >= radius >= 0.
    class CapsuleVolume : public CollisionVolume {
    public:
        CapsuleVolume(float halfHeight, float radius)
            : CollisionVolume(VolumeType::Capsule), halfHeight(halfHeight), radius(radius) {}
        float GetHalfHeight() const { return halfHeight; }
        float GetRadius() const { return radius; }
        // Half length of the inner segment, halfHeight - radius (never negative).
        float GetSegmentHalfLength() const { return halfHeight > radius ? halfHeight - radius : 0.0f; }

        bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside = false) const override;
        bool LocalBounds(VolumeBounds& out) const override;
        // Tight: the rotated segment's box grown by the radius, |R e_y| h + r per axis.
        bool WorldBounds(const Pose& pose, VolumeBounds& out) const override;
        void Describe(VolumeWriter& out) const override;  // "halfHeight", "radius"
        VolumeDrawing Drawing() const override;           // a capsule mesh made for these values

    protected:
        float halfHeight;
        float radius;
    };
}
