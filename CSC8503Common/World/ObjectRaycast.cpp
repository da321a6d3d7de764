#include "CollisionDetection.h"
#include "GameObject.h"

using namespace NCL::CSC8503;

bool CollisionDetection::RayIntersection(const Ray& r, GameObject& object, RayCollision& collision,
                                         bool hitFromInside) {
    const CollisionVolume* volume = object.GetBoundingVolume();
    if (!volume || !volume->Raycast(r, object.GetConstTransform(), collision, hitFromInside)) {
        return false;
    }
    collision.node = &object;
    return true;
}
