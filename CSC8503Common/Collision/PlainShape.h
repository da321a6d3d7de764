#pragma once
#include "Quaternion.h"
#include "Ray.h"
#include "RayPrimitives.h"
#include "Vector3.h"

#include <cstdint>

namespace NCL::CSC8503 {
    // A volume's values at a pose as plain numbers (CollisionVolume::MakePlainShape), kept beside
    // an acceleration structure's tree; tested with the volume's own primitives, so bit-identical
    // to its Raycast. Kinds are primitives; Live: no plain form, test the volume itself.
    struct PlainShape {
        enum Kind : uint32_t { None = 0, Sphere, Box, OrientedBox, Live };

        Maths::Vector3 position;
        uint32_t kind = None;
        Maths::Vector3 halfSizes;       // Box, OrientedBox
        float radius = 0.0f;            // Sphere
        Maths::Quaternion orientation;  // OrientedBox
    };
    static_assert(sizeof(PlainShape) == 48, "three quarters of a cache line, so a slot can add 16 bytes");

    namespace CollisionDetection {
        // The primitive test of `s` (RayPrimitives.h contract); None and Live never hit here.
        inline bool RayPlainShapeIntersection(const Ray& r, const PlainShape& s, RayCollision& c,
                                              bool hitFromInside = false) {
            switch (s.kind) {
                case PlainShape::Sphere:
                    return RaySphereIntersection(r, s.position, s.radius, c, hitFromInside);
                case PlainShape::Box:
                    return RayBoxIntersection(r, s.position, s.halfSizes, c, hitFromInside);
                case PlainShape::OrientedBox:
                    return RayOBBIntersection(r, s.position, s.orientation, s.halfSizes, c, hitFromInside);
                default:
                    return false;
            }
        }
    }
}
