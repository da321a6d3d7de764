// The volumes the tutorial does not cover, provided to the student's RayIntersection: the
// project's own tests, with the tutorial's convention (a fresh distance limit, so a hit is never
// rejected for being farther than what came in).
#include "ExerciseCollisionDetection.h"

namespace NCL::CSC8503::Exercise {
    namespace {
        bool Provided(const Ray& r, const Transform& worldTransform, const CollisionVolume& volume,
                      RayCollision& collision) {
            RayCollision hit;
            if (!volume.Raycast(r, worldTransform.GetPose(), hit)) {
                return false;
            }
            collision.collidedAt = hit.collidedAt;
            collision.normal = hit.normal;
            collision.rayDistance = hit.rayDistance;
            return true;
        }
    }

    bool CollisionDetection::RayCapsuleIntersection(const Ray& r, const Transform& worldTransform,
                                                    const CapsuleVolume& volume, RayCollision& collision) {
        return Provided(r, worldTransform, volume, collision);
    }

    bool CollisionDetection::RayMeshIntersection(const Ray& r, const Transform& worldTransform,
                                                 const MeshVolume& volume, RayCollision& collision) {
        return Provided(r, worldTransform, volume, collision);
    }
}
