#pragma once
#include "Layers.h"

#include <limits>
#include <vector>

namespace NCL::CSC8503 {
    class GameObject;

    // What a world query looks for. Filters (layers, ignore list, max distance) are applied in the
    // world query alone; hitFromInside is handed down to the shape tests (CollisionDetection.h).
    struct RaycastSettings {
        // Furthest distance along the ray, inclusive: a hit at exactly maxDistance counts. NaN or
        // a negative value finds nothing.
        float maxDistance = std::numeric_limits<float>::max();
        // Objects are tested only when LayerBit(object.GetLayer()) & layerMask (Layers.h).
        LayerMask layerMask = DefaultRaycastLayers;
        // Objects never reported (for example the object the ray starts from).
        std::vector<const GameObject*> ignore;
        // Whether a ray that starts inside a volume hits it at distance 0 (CollisionDetection.h).
        bool hitFromInside = false;
    };

    enum class RaycastMode {
        Closest,  // the nearest hit; equal distances are broken by the lower world ID
        Any,      // some hit within range, found with an early out; which one is unspecified
        All       // every object hit (one entry each), sorted by distance then world ID
    };
}
