#pragma once
// Ray tests on a volume at a Pose (tier 2), by RayPrimitives.h's contract: the ray goes into the
// volume's frame where needed, a primitive runs, the hit comes back to world space. Each is
// defined in its volume's .cpp.
#include "Pose.h"
#include "Ray.h"

namespace NCL::CSC8503 {
    class AABBVolume;
    class OBBVolume;
    class SphereVolume;
    class CapsuleVolume;
    class MeshVolume;
    class CollisionVolume;
}

namespace NCL::CSC8503::CollisionDetection {
    bool RaySphereIntersection(const Ray& r, const Pose& worldPose, const SphereVolume& volume,
                               RayCollision& collision, bool hitFromInside = false);
    // World position only; the orientation is ignored (AABBVolume.h).
    bool RayAABBIntersection(const Ray& r, const Pose& worldPose, const AABBVolume& volume,
                             RayCollision& collision, bool hitFromInside = false);
    bool RayOBBIntersection(const Ray& r, const Pose& worldPose, const OBBVolume& volume,
                            RayCollision& collision, bool hitFromInside = false);
    // Capsule along the pose's local Y (CapsuleVolume.h); Real-Time Collision Detection 5.3.7:
    // the lateral cylinder surface and the two end spheres, nearest entry wins.
    bool RayCapsuleIntersection(const Ray& r, const Pose& worldPose, const CapsuleVolume& volume,
                                RayCollision& collision, bool hitFromInside = false);
    // The mesh's nearest triangle, with the ray moved into the mesh's frame as for an OBB
    // (MeshVolume.h: a surface, so there is no inside; back faces per the volume).
    bool RayMeshIntersection(const Ray& r, const Pose& worldPose, const MeshVolume& volume,
                             RayCollision& collision);

    // The tutorial's dispatcher: volume.Raycast (each type's own test above). Types without a
    // ray test (Compound, Invalid) never hit.
    bool RayIntersection(const Ray& r, const Pose& worldPose, const CollisionVolume& volume,
                         RayCollision& collision, bool hitFromInside = false);
}
