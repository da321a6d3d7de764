#pragma once
// Every section the grader grades, with its checks, in the order they are printed: required
// (the tutorial's own code and the provided mouse ray), from the theory, Further Work, beyond
// the tutorial. Each section's file holds its checks and the geometry of each case.
#include "GradeModel.h"

#include <vector>

namespace NCL::CSC8503::Grader {
    std::vector<SectionDef> ShapeSections();   // dispatch, sphere, aabb, obb (ShapeSections.cpp)
    std::vector<SectionDef> WorldSections();   // world (required), layers (further work)
    std::vector<SectionDef> CameraSections();  // mouse (required), sight, debug (further work)
    std::vector<SectionDef> TheorySections();  // plane, triangle
    SectionDef BeyondSection();                // the tutorial's own bugs, explained

    // All of them, grouped by kind: required, theory, further work, beyond.
    std::vector<SectionDef> AllSections();
}
