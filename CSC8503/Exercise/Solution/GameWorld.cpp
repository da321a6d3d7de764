// The tutorial's world query, solved: the nearest hit (ties go to the object first in the list,
// the lower world ID) or, in first-hit mode, the first hit found with its own point and distance.
#include "ExerciseGameWorld.h"

namespace NCL::CSC8503::Exercise {
using namespace NCL::Maths;

// Section "Main File".
bool GameWorld::Raycast(Ray& r, RayCollision& closestCollision, bool closestObject) const {
    return Raycast(r, closestCollision, closestObject, AllLayers);
}

}  // namespace NCL::CSC8503::Exercise
