#pragma once
// Ray tests in three tiers (GUIDE.md):
//  1. primitives on plain numbers: RayBoxIntersection, RayPlaneIntersection, RayTriangleIntersection;
//  2. shape tests that move the ray into the volume's frame and the result back to world space,
//     and the dispatcher RayIntersection that picks one by VolumeType;
//  3. the world query (GameWorld::Raycast*) that loops, filters and keeps the closest.
//
// Contract shared by every test below (Jolt's RaySphere.h is the model):
//  - The ray is in WORLD space and its direction is unit length (Ray guarantees it). An invalid
//    ray (Ray::IsValid() false) never hits.
//  - Closest hit in/out: a test returns true only for a hit at distance t with 0 <= t <=
//    collision.rayDistance, and then sets rayDistance = t (world units along the ray),
//    collidedAt (world point) and normal (world, unit, outward from the surface). On a miss it
//    returns false and leaves `collision` untouched. `node` is never written here except by the
//    GameObject form of RayIntersection.
//  - Grazing (tangent) rays count as hits. Nothing behind the origin is ever hit.
//  - Rays that START INSIDE a solid volume (sphere, boxes, capsule): with hitFromInside false
//    (the default, as Unity and Box2D) the volume is not hit at all; with it true the hit is at
//    distance 0, at the ray origin, with normal = -direction (as Jolt and PhysX report it). A ray
//    starting exactly on the surface is not inside: it hits at 0 if it moves inward, else misses.
//  - Volume sizes are world units; the transform's scale is ignored (CollisionVolume.h).
#include "Camera.h"
#include "Maths/Matrix4.h"
#include "Maths/Plane.h"
#include "Maths/Quaternion.h"
#include "Maths/Vector2.h"
#include "Ray.h"

namespace NCL {
    class AABBVolume;
    class OBBVolume;
    class SphereVolume;
    class CapsuleVolume;
    class MeshVolume;
    class CollisionVolume;
}

namespace NCL::CSC8503 {
    class GameObject;
    class Transform;

    namespace CollisionDetection {
        using Maths::Matrix4;
        using Maths::Plane;
        using Maths::Quaternion;
        using Maths::Vector2;
        using Maths::Vector3;

        // ---- Tier 1: primitives --------------------------------------------------------------

        // The tutorial's "reduced" box test: for each axis only the face the ray approaches can be
        // its entry, and the entry is the furthest of those three planes. `boxPos` is the box
        // centre and `boxSize` its HALF dimensions (>= 0), axis-aligned in the ray's frame.
        // Fixes against the tutorial: no epsilon (points outside the box are never accepted); an
        // axis with direction exactly 0 misses at once unless the origin lies within that slab;
        // a ray starting inside follows the inside rule above.
        bool RayBoxIntersection(const Ray& r, const Vector3& boxPos, const Vector3& boxSize,
                                RayCollision& collision, bool hitFromInside = false);

        // A plane is a two-sided surface, not a solid: hit where the ray crosses it, at
        // t = -(Dot(origin, n) + d) / Dot(direction, n), when 0 <= t <= rayDistance. A ray parallel
        // to the plane (Dot(direction, n) == 0) misses, even one lying in it. The normal returned
        // faces the ray's origin (n or -n). Fixes the tutorial, which never set rayDistance and
        // accepted planes behind the ray.
        bool RayPlaneIntersection(const Ray& r, const Plane& p, RayCollision& collision);

        // The tutorial's method: hit the triangle's plane, then keep the point only if it is
        // inside the three edge planes (boundary included). Two-sided unless `cullBackFaces`, when
        // a ray arriving from behind (the side opposite the counter-clockwise a, b, c normal)
        // misses. Degenerate triangles never hit. The normal returned faces the ray.
        bool RayTriangleIntersection(const Ray& r, const Vector3& a, const Vector3& b, const Vector3& c,
                                     RayCollision& collision, bool cullBackFaces = false);

        // ---- Tier 2: shapes at a transform, and the dispatcher -----------------------------

        bool RaySphereIntersection(const Ray& r, const Transform& worldTransform, const SphereVolume& volume,
                                   RayCollision& collision, bool hitFromInside = false);
        // World position only; the orientation is ignored (AABBVolume.h).
        bool RayAABBIntersection(const Ray& r, const Transform& worldTransform, const AABBVolume& volume,
                                 RayCollision& collision, bool hitFromInside = false);
        // The ray is moved into the box's frame (subtract position, rotate by the conjugate
        // orientation), tested as an AABB at the origin, and the point and normal rotated back.
        bool RayOBBIntersection(const Ray& r, const Transform& worldTransform, const OBBVolume& volume,
                                RayCollision& collision, bool hitFromInside = false);
        // Capsule along the transform's local Y (CapsuleVolume.h); Real-Time Collision Detection
        // 5.3.7: the lateral cylinder surface and the two end spheres, nearest entry wins.
        bool RayCapsuleIntersection(const Ray& r, const Transform& worldTransform, const CapsuleVolume& volume,
                                    RayCollision& collision, bool hitFromInside = false);

        // The mesh's nearest triangle, with the ray moved into the object's frame as for an OBB
        // (MeshVolume.h: a surface, so hitFromInside has no effect; back faces per the volume).
        bool RayMeshIntersection(const Ray& r, const Transform& worldTransform, const MeshVolume& volume,
                                 RayCollision& collision);

        // Dispatch on volume.type. Types without a ray test (Compound, Invalid) never hit.
        bool RayIntersection(const Ray& r, const Transform& worldTransform, const CollisionVolume& volume,
                             RayCollision& collision, bool hitFromInside = false);
        // The tutorial's entry point: tests the object's volume at its transform (an object without
        // a volume never hits) and, on a hit, also sets collision.node = &object.
        bool RayIntersection(const Ray& r, GameObject& object, RayCollision& collision, bool hitFromInside = false);

        // ---- Tier 2 on plain numbers: the shape tests above with the volume's values passed in
        // (the Transform forms forward to these, so both give bit-identical results). A world
        // acceleration structure that keeps copies of those values calls them without touching
        // the object. Contracts as the Transform forms.

        // Sphere of `radius` (>= 0) centred at `spherePos` (world).
        bool RaySphereIntersection(const Ray& r, const Vector3& spherePos, float radius, RayCollision& collision,
                                   bool hitFromInside = false);
        // Box of half dimensions `halfDims` (>= 0) centred at `boxPos` (world), rotated by the unit
        // quaternion `orientation`.
        bool RayOBBIntersection(const Ray& r, const Vector3& boxPos, const Quaternion& orientation,
                                const Vector3& halfDims, RayCollision& collision, bool hitFromInside = false);

        // ---- Rays from matrices and the mouse -------------------------------------------------

        // The camera's model matrix from its values, without a general inverse, as the tutorial
        // derives it: Translation(position) * Rotation(yaw, Y) * Rotation(pitch, X).
        Matrix4 GenerateInverseView(const Camera& c);
        // The inverse of Matrix4::Perspective(nearPlane, farPlane, aspect, fov) from the same
        // values, the tutorial's closed form (1/a, 1/b, 1/e, 1/d and -c/(d e)).
        Matrix4 GenerateInverseProjection(float aspect, float fov, float nearPlane, float farPlane);

        // Screen to world. screenPos.x, .y are window coordinates in pixels with the origin at the
        // TOP-LEFT (as a window reports the mouse; the centre of pixel (i, j) is (i + 0.5, j + 0.5));
        // screenPos.z is a depth-buffer value in [0, 1], 0 on the near plane and 1 on the far
        // plane (as gluUnProject and glm::unProject take it). screenSize is the window in pixels.
        Vector3 Unproject(const Vector3& screenPos, const Camera& cam, const Vector2& screenSize);

        // The ray through a mouse position (window pixels, top-left origin, as Unproject). It starts
        // ON THE NEAR PLANE (depth 0) and points towards the far plane (depth 1), unit length. The
        // tutorial unprojected at NDC z = +-0.99999 and started at the camera position instead.
        Ray BuildRayFromMouse(const Camera& cam, const Vector2& mousePos, const Vector2& screenSize);

        // The ray an object "looks along": from the model matrix's translation along its -Z column,
        // normalised (so a scaled matrix still gives a unit direction).
        Ray BuildRayFromModelMatrix(const Matrix4& modelMatrix);
    }
}
