#pragma once
#include "Quaternion.h"
#include "Vector3.h"

namespace NCL::CSC8503 {
    // Where a volume is: a world position and a unit orientation, plain values with no change hook
    // and no scale (volume sizes are world units; CollisionVolume.h). The shape tests take a Pose;
    // the world's Transform converts to one, so the tutorial's calls with a Transform still read
    // `RaySphereIntersection(ray, object->GetTransform(), *sphere, collision)`.
    struct Pose {
        Maths::Vector3 position;
        Maths::Quaternion orientation;  // unit length (Transform normalises it)
    };
}
