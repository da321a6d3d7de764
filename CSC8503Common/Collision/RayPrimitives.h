#pragma once
// Tier 1 of the ray tests (World/CollisionDetection.h lists all three): primitives on plain
// numbers, knowing nothing of volumes, objects or transforms. Contract of every test here and in
// RayShapes.h (Jolt's RaySphere.h is the model):
//  - The ray is in WORLD space and its direction is unit length (Ray guarantees it). An invalid
//    ray (Ray::IsValid() false) never hits.
//  - Closest hit in/out: a test returns true only for a hit at distance t with 0 <= t <=
//    collision.rayDistance, and then sets rayDistance = t (world units along the ray),
//    collidedAt (world point) and normal (world, unit, outward from the surface). On a miss it
//    returns false and leaves `collision` untouched. `node` is never written by a ray test.
//  - Grazing (tangent) rays count as hits. Nothing behind the origin is ever hit.
//  - Rays that START INSIDE a solid (sphere, boxes, capsule): with hitFromInside false (the
//    default, as Unity and Box2D) the solid is not hit at all; with it true the hit is at
//    distance 0, at the ray origin, with normal = -direction (as Jolt and PhysX report it). A ray
//    starting exactly on the surface is not inside: it hits at 0 if it moves inward, else misses.
#include "Plane.h"
#include "Quaternion.h"
#include "Ray.h"
#include "Vector3.h"

namespace NCL::CSC8503::CollisionDetection {
    // The tutorial's "reduced" box test: for each axis only the face the ray approaches can be
    // its entry, and the entry is the furthest of those three planes. `boxPos` is the box centre
    // and `boxHalfSize` its HALF dimensions (>= 0; the tutorial called it boxSize), axis-aligned
    // in the ray's frame. Fixes against the tutorial: no epsilon (points outside the box are never
    // accepted); an axis with direction exactly 0 misses at once unless the origin lies within
    // that slab; a ray starting inside follows the inside rule above.
    bool RayBoxIntersection(const Ray& r, const Maths::Vector3& boxPos, const Maths::Vector3& boxHalfSize,
                            RayCollision& collision, bool hitFromInside = false);

    // A plane is a two-sided surface, not a solid: hit where the ray crosses it, at
    // t = -(Dot(origin, n) + d) / Dot(direction, n), when 0 <= t <= rayDistance. A ray parallel
    // to the plane (Dot(direction, n) == 0) misses, even one lying in it. The normal returned
    // faces the ray's origin (n or -n). Fixes the tutorial, which never set rayDistance and
    // accepted planes behind the ray.
    bool RayPlaneIntersection(const Ray& r, const Maths::Plane& p, RayCollision& collision);

    // The tutorial's method: hit the triangle's plane, then keep the point only if it is inside
    // the three edge planes (boundary included). Two-sided unless `cullBackFaces`, when a ray
    // arriving from behind (the side opposite the counter-clockwise a, b, c normal) misses.
    // Degenerate triangles never hit. The normal returned faces the ray.
    bool RayTriangleIntersection(const Ray& r, const Maths::Vector3& a, const Maths::Vector3& b,
                                 const Maths::Vector3& c, RayCollision& collision, bool cullBackFaces = false);

    // Sphere of `radius` (>= 0) centred at `spherePos` (world). Ray Tracing Gems ch. 7: the
    // discriminant from the closest-approach vector, the near root as c / q.
    bool RaySphereIntersection(const Ray& r, const Maths::Vector3& spherePos, float radius,
                               RayCollision& collision, bool hitFromInside = false);

    // Box of half dimensions `halfDims` (>= 0) centred at `boxPos` (world), rotated by the unit
    // quaternion `orientation`: the ray is moved into the box's frame (subtract position, rotate
    // by the conjugate orientation), tested with RayBoxIntersection at the origin, and the point
    // and normal rotated back.
    bool RayOBBIntersection(const Ray& r, const Maths::Vector3& boxPos, const Maths::Quaternion& orientation,
                            const Maths::Vector3& halfDims, RayCollision& collision, bool hitFromInside = false);
}
