#pragma once
// Internal to the ray tests (RayPrimitives.cpp, RayShapes.cpp): the one place that writes a
// RayCollision, so that the closest-hit in/out contract (CollisionDetection.h) is kept alike by all.
#include "Ray.h"

namespace NCL::CSC8503::RayHitRecord {
    // True when t is a distance the caller still wants: 0 <= t <= rayDistance (NaN never is).
    inline bool Wanted(float t, const RayCollision& collision) {
        return t >= 0.0f && t <= collision.rayDistance;
    }

    // Writes the hit and returns true, or returns false untouched when t is not wanted.
    inline bool Record(RayCollision& collision, float t, const Vector3& worldPoint, const Vector3& worldNormal) {
        if (!Wanted(t, collision)) {
            return false;
        }
        collision.rayDistance = t == 0.0f ? 0.0f : t;  // never report -0
        collision.collidedAt = worldPoint;
        collision.normal = worldNormal;
        return true;
    }

    // The inside rule: a ray starting inside a solid hits at its origin, distance 0, normal -direction.
    inline bool RecordInside(RayCollision& collision, const Ray& r) {
        return Record(collision, 0.0f, r.GetPosition(), -r.GetDirection());
    }
}
