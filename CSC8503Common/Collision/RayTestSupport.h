#pragma once
// Internal to the ray tests (RayPrimitives.cpp and the volumes' .cpp files): the one place that
// writes a RayCollision, so that the closest-hit in/out contract (RayShapes.h) is kept alike by
// all, and the pieces several shape tests share.
#include "Matrix3.h"
#include "Pose.h"
#include "Ray.h"

#include <cmath>

namespace NCL::CSC8503::RayHitRecord {
    // True when t is a distance the caller still wants: 0 <= t <= rayDistance (NaN never is).
    inline bool Wanted(float t, const RayCollision& collision) {
        return t >= 0.0f && t <= collision.rayDistance;
    }

    // Writes the hit and returns true, or returns false untouched when t is not wanted.
    inline bool Record(RayCollision& collision, float t, const Maths::Vector3& worldPoint,
                       const Maths::Vector3& worldNormal) {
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

namespace NCL::CSC8503::RayTestSupport {
    // Entry distance of a unit-direction ray into a sphere it starts outside of (or on).
    // `f` is origin - centre. Returns false when the ray misses or the sphere is behind it.
    // Ray Tracing Gems, ch. 7 ("Precision improvements for ray/sphere intersection"): the
    // discriminant from the closest-approach vector, the near root as c / q.
    inline bool SphereEntry(const Maths::Vector3& f, const Maths::Vector3& d, float radius, float& t) {
        const float c = Maths::Vector3::Dot(f, f) - radius * radius;
        const float b = -Maths::Vector3::Dot(f, d);  // distance along the ray to the closest approach
        if (b < 0.0f) {
            return false;  // moving away from the centre
        }
        const Maths::Vector3 v = f + d * b;  // centre to the closest point
        const float disc = radius * radius - Maths::Vector3::Dot(v, v);
        if (disc < 0.0f) {
            return false;
        }
        const float q = b + std::sqrt(disc);  // the far root
        t = q > 0.0f ? (c > 0.0f ? c / q : 0.0f) : 0.0f;
        return true;
    }

    // v normalised, or `fallback` when v is (nearly) zero.
    inline Maths::Vector3 NormalOr(const Maths::Vector3& v, const Maths::Vector3& fallback) {
        const Maths::Vector3 n = v.Normalised();
        return n.LengthSquared() > 0.5f ? n : fallback;
    }

    // A ray moved into a body's frame, as the tutorial's RayOBBIntersection does it: origin
    // relative to the body position, both rotated by the conjugate orientation. Rotation keeps
    // lengths, so distances along the local ray are world distances.
    // The matrix back to world space is made only when asked for (ToWorld()), after a hit: most
    // tests miss, and it is the same matrix either way.
    struct LocalRay {
        Maths::Quaternion orientation;
        Maths::Vector3 origin;
        Maths::Vector3 direction;

        LocalRay(const Ray& r, const Maths::Vector3& position, const Maths::Quaternion& orientation)
            : orientation(orientation) {
            const Maths::Matrix3 toLocal(orientation.Conjugate());
            origin = toLocal * (r.GetPosition() - position);
            direction = (toLocal * r.GetDirection()).Normalised();
        }
        LocalRay(const Ray& r, const Pose& pose) : LocalRay(r, pose.position, pose.orientation) {}
        Maths::Matrix3 ToWorld() const { return Maths::Matrix3(orientation); }
    };
}
