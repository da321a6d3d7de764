#pragma once
// Internal to the ray tests: the one place that writes a RayCollision (the closest-hit in/out
// contract), and pieces several shape tests share.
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
    // Entry distance into a sphere the ray starts outside of (or on); `f` = origin - centre; false
    // on a miss or a sphere behind. Ray Tracing Gems ch. 7 (closest-approach discriminant, c / q).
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

    // A ray in a body's frame (relative origin, conjugate rotation); distances stay world
    // distances. ToWorld() makes the matrix back only when a hit needs it.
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
