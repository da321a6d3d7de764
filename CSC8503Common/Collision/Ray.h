#pragma once
#include "Vector3.h"
#include <limits>

namespace NCL::CSC8503 {
    // A half-line: every point position + direction * t for t >= 0, in world space unless a
    // function says otherwise.
    class Ray {
    public:
        Ray() = default;  // invalid: zero direction
        // Normalises `direction`. A zero or non-finite direction, or a non-finite position, gives
        // IsValid() false: a ray every query treats as hitting nothing.
        Ray(const Maths::Vector3& position, const Maths::Vector3& direction);

        const Maths::Vector3& GetPosition() const { return position; }
        const Maths::Vector3& GetDirection() const { return direction; }  // unit length when IsValid()
        // The point at distance t along the ray.
        Maths::Vector3 PointAt(float t) const { return position + direction * t; }

        // Finite position and a finite, unit-length direction.
        bool IsValid() const { return valid; }

    protected:
        Maths::Vector3 position;   // world space origin
        Maths::Vector3 direction;  // world space, unit length when valid
        bool valid = false;
    };

    // A ray query's result, both ways: in, rayDistance is the furthest distance still wanted (a
    // hit at it counts); out, a test returning true has written every field, false nothing.
    struct RayCollision {
        void* node = nullptr;  // what was hit: the GameObject for world queries, else untouched
        Maths::Vector3 collidedAt;    // WORLD space point of the hit
        Maths::Vector3 normal;        // WORLD space unit surface normal at the hit, facing the ray
        float rayDistance = std::numeric_limits<float>::max();  // world units along the ray

        RayCollision() = default;
        RayCollision(void* node, const Maths::Vector3& collidedAt) : node(node), collidedAt(collidedAt) {}
    };
}
