// The tutorial's Further Work, solved.
#include "Debug.h"
#include "ExerciseGameWorld.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

// Further Work 1 (layers): the Main File loop over the objects whose layer is in the mask.
bool GameWorld::Raycast(Ray& r, RayCollision& closestCollision, bool closestObject, LayerMask layerMask) const {
    RayCollision collision;
    bool found = false;
    for (GameObject* object : gameObjects) {
        if (!object || !object->GetBoundingVolume() || (LayerBit(object->GetLayer()) & layerMask) == 0) {
            continue;
        }
        RayCollision thisCollision;
        if (!CollisionDetection::RayIntersection(r, *object, thisCollision)) {
            continue;
        }
        thisCollision.node = object;
        if (!closestObject) {
            closestCollision = thisCollision;
            return true;
        }
        if (!found || thisCollision.rayDistance < collision.rayDistance) {
            collision = thisCollision;
            found = true;
        }
    }
    if (found) {
        closestCollision = collision;
    }
    return found;
}

// Further Work 2 (sight): forward is the negated third column of the model matrix; Ray
// normalises it, so a scaled matrix still gives a unit direction.
Ray CollisionDetection::BuildRayFromModelMatrix(const Matrix4& modelMatrix) {
    return Ray(modelMatrix.GetPositionVector(), -modelMatrix.GetColumn(2).ToVector3());
}

// Further Work 3 (debug lines).
void CollisionDetection::DrawRay(const Ray& r, bool hit, const RayCollision& collision, float missLength,
                                 const Vector4& colour, float seconds) {
    const Vector3 end = hit ? collision.collidedAt : r.GetPosition() + r.GetDirection() * missLength;
    Debug::DrawLine(r.GetPosition(), end, colour, seconds);
}

}  // namespace NCL::CSC8503::Exercise
