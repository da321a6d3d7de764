#pragma once
// The tutorial's GameWorld as the student's code sees it (CSC8503/Exercise): the objects to cast
// against, in world-ID order, not owned. In the exercise build the framework's GameWorld builds
// one of these for each query (the active objects that the query does not ignore) and calls
// Raycast on it.
#include "ExerciseCollisionDetection.h"
#include "Layers.h"

#include <vector>

namespace NCL::CSC8503::Exercise {
    class GameWorld {
    public:
        GameWorld() = default;
        explicit GameWorld(std::vector<GameObject*> objects) : gameObjects(std::move(objects)) {}

        // Adds `o` to the list; the caller keeps ownership.
        void AddGameObject(GameObject* o) { gameObjects.push_back(o); }
        const std::vector<GameObject*>& GetGameObjects() const { return gameObjects; }

        // The student's, in GameWorld.cpp ("Main File"): every object tested with
        // CollisionDetection::RayIntersection; closestObject true keeps the nearest hit, false
        // returns the first found. On a hit closestCollision.node is the GameObject*.
        bool Raycast(Ray& r, RayCollision& closestCollision, bool closestObject = false) const;
        // Further Work 1 (layers), in FurtherWork.cpp: as Raycast, testing only the objects whose
        // layer is in the mask (LayerBit(o->GetLayer()) & layerMask, Layers.h).
        bool Raycast(Ray& r, RayCollision& closestCollision, bool closestObject, LayerMask layerMask) const;

    protected:
        std::vector<GameObject*> gameObjects;
    };
}
