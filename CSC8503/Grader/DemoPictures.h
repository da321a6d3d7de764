#pragma once
// The grade page's pictures: the student's demo (the exercise build on the student's folder) and
// the reference demo run on the same script, each in its own folder under the page's, with a
// wall-clock limit (a student's loop in the demo costs that limit, then the run is killed). The
// clicks are paired with the mouse rays of each run's events.jsonl, in order, and each hit point
// is projected into the picture with the scene's camera (the script must not move the camera).
#include "GradePage.h"

#include <string>

namespace NCL::CSC8503::Grader {
    struct PictureRun {
        std::string studentDemo;    // csc8503-demo built on the student's folder
        std::string referenceDemo;  // the reference csc8503-demo
        std::string script;         // the clicks (CSC8503/Grader/grade-clicks.txt)
        std::string sceneFile;      // the scene both demos load (its "camera" projects the points)
        std::string outDir;         // the page's folder; runs go to <outDir>/student and /reference
        double wallSeconds = 60;
    };

    Pictures MakePictures(const PictureRun& run);
}
