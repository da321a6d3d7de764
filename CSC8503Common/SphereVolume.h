#pragma once
#include "CollisionVolume.h"

namespace NCL {
    // A sphere centred on the object's world position; radius >= 0.
    class SphereVolume : public CollisionVolume {
    public:
        explicit SphereVolume(float sphereRadius = 1.0f) : CollisionVolume(VolumeType::Sphere), radius(sphereRadius) {}
        float GetRadius() const { return radius; }

    protected:
        float radius;
    };
}
