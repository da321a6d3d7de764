#pragma once
#include "CollisionVolume.h"

namespace NCL::CSC8503 {
    // A sphere centred on the pose's position; radius >= 0. Its bounds ignore the orientation.
    class SphereVolume : public CollisionVolume {
    public:
        explicit SphereVolume(float sphereRadius = 1.0f) : CollisionVolume(VolumeType::Sphere), radius(sphereRadius) {}
        float GetRadius() const { return radius; }

        bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside = false) const override;
        bool LocalBounds(VolumeBounds& out) const override;
        bool WorldBounds(const Pose& pose, VolumeBounds& out) const override;
        PlainShape MakePlainShape(const Pose& pose) const override;
        void Describe(VolumeWriter& out) const override;  // "radius"
        VolumeDrawing Drawing() const override;           // the unit sphere scaled by the radius

    protected:
        float radius;
    };
}
