#pragma once
// Ray tests on plain numbers (tier 1 of three). Contract of every test here and in RayShapes.h:
//  - World-space ray with a unit direction; an invalid ray never hits.
//  - Closest hit in/out: true only for a hit at 0 <= t <= collision.rayDistance, then rayDistance,
//    collidedAt and normal (world, unit, outward) are set; a miss writes nothing; `node` never.
//  - Grazing rays hit; nothing behind the origin does.
//  - A ray starting inside a solid misses it, unless hitFromInside: then t = 0 at the origin with
//    normal -direction. Starting on the surface is not inside (hits at 0 only moving inward).
#include "Plane.h"
#include "Quaternion.h"
#include "Ray.h"
#include "Vector3.h"

namespace NCL::CSC8503::CollisionDetection {
    // Axis-aligned box at `boxPos` with HALF dimensions `boxHalfSize` (>= 0), by the tutorial's
    // reduced test (the entry is the furthest of the three approached faces). Exact bounds; a zero
    // direction component misses unless the origin lies within that slab.
    bool RayBoxIntersection(const Ray& r, const Maths::Vector3& boxPos, const Maths::Vector3& boxHalfSize,
                            RayCollision& collision, bool hitFromInside = false);

    // Two-sided plane, not a solid: t = -(Dot(origin, n) + d) / Dot(direction, n). A parallel ray
    // misses, even one lying in the plane. The normal faces the ray's origin (n or -n).
    bool RayPlaneIntersection(const Ray& r, const Maths::Plane& p, RayCollision& collision);

    // The triangle's plane, then inside the three edge planes (boundary included). Two-sided
    // unless `cullBackFaces` (a ray from behind the counter-clockwise a, b, c normal misses).
    // Degenerate triangles never hit. The normal faces the ray.
    bool RayTriangleIntersection(const Ray& r, const Maths::Vector3& a, const Maths::Vector3& b,
                                 const Maths::Vector3& c, RayCollision& collision, bool cullBackFaces = false);

    // Sphere of `radius` (>= 0) at `spherePos`. Ray Tracing Gems ch. 7 (discriminant from the
    // closest-approach vector, near root as c / q).
    bool RaySphereIntersection(const Ray& r, const Maths::Vector3& spherePos, float radius,
                               RayCollision& collision, bool hitFromInside = false);

    // Box of half dimensions `halfDims` at `boxPos`, turned by the unit `orientation`: the ray
    // goes into the box's frame (conjugate rotation), RayBoxIntersection, and back.
    bool RayOBBIntersection(const Ray& r, const Maths::Vector3& boxPos, const Maths::Quaternion& orientation,
                            const Maths::Vector3& halfDims, RayCollision& collision, bool hitFromInside = false);
}
