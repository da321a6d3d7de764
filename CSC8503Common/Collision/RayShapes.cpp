#include "RayShapes.h"

#include "CollisionVolume.h"

using namespace NCL::CSC8503;

bool CollisionDetection::RayIntersection(const Ray& r, const Pose& worldPose, const CollisionVolume& volume,
                                         RayCollision& collision, bool hitFromInside) {
    return volume.Raycast(r, worldPose, collision, hitFromInside);
}
