// The tutorial's world query (Physics - Raycasting). It starts as the tutorial's functions start,
// returning false: fill it in.
#include "ExerciseGameWorld.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

// Section "Main File": go through every object in gameObjects, test it with
// CollisionDetection::RayIntersection; closestObject: keep the nearest, else return the first.
bool GameWorld::Raycast(Ray& r, RayCollision& closestCollision, bool closestObject) const {
    return false;
}

}  // namespace NCL::CSC8503::Exercise
