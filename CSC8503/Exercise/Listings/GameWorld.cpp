// The tutorial framework's GameWorld::Raycast as it shipped (the loop the "Main File" section
// describes), verbatim. Its first-hit mode copies the empty accumulator `collision`, not the
// hit: the right object, with collidedAt (0, 0, 0) and rayDistance FLT_MAX (kept on purpose).
#include "ExerciseGameWorld.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

bool GameWorld::Raycast(Ray& r, RayCollision& closestCollision, bool closestObject) const {
    //The simplest raycast just goes through each object and sees if there's a collision
    RayCollision collision;

    for (auto& i : gameObjects) {
        if (!i->GetBoundingVolume()) { //objects might not be collideable etc...
            continue;
        }
        RayCollision thisCollision;
        if (CollisionDetection::RayIntersection(r, *i, thisCollision)) {

            if (!closestObject) {
                closestCollision        = collision;
                closestCollision.node = i;
                return true;
            }
            else {
                if (thisCollision.rayDistance < collision.rayDistance) {
                    thisCollision.node = i;
                    collision = thisCollision;
                }
            }
        }
    }
    if (collision.node) {
        closestCollision        = collision;
        closestCollision.node = collision.node;
        return true;
    }
    return false;
}

}  // namespace NCL::CSC8503::Exercise
