#pragma once
#include "Quaternion.h"
#include "Vector3.h"

namespace NCL::CSC8503 {
    // Where a volume is: world position and unit orientation, no scale. The shape tests take one;
    // a Transform converts to it, so the tutorial's calls with a Transform still compile.
    struct Pose {
        Maths::Vector3 position;
        Maths::Quaternion orientation;  // unit length (Transform normalises it)
    };
}
