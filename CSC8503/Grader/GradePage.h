#pragma once
// grade.html: one self-contained page (CSS inline, no network; pictures by relative names) in the
// demo report page's look, with links to the two demo runs' own report pages. Sections, each
// with an id a browser test can look for:
//   #summary     the verdict, the exit code, a row per section (tr.section.ok / .bad)
//   #section-ID  one per section: what it covers, a row per check (tr.check.ok / .bad) and, for
//                a failing check, its first failing case: cast, object, expected, got, note
//   #pictures    the grader's clicks on the tutorial's scene: the student's demo beside the
//                reference demo (figure.student / figure.reference), both rays drawn by the demo;
//                a click whose selection differs is div.click-pair.differs, and each hit point is
//                marked on its picture (span.mark.student / span.mark.reference)
#include "GradeReport.h"

#include <string>
#include <vector>

namespace NCL::CSC8503::Grader {
    // One click of the grader's script, as both demos answered it.
    struct ClickPair {
        int line = 0;                // script line of the click
        double x = 0, y = 0;         // the click, window pixels
        std::string screenshot;      // the picture taken after it (same name in both runs)
        struct Answer {
            bool present = false;    // the run logged a ray for this click
            std::string object;      // "" for a miss
            double distance = 0;
            double point[3] = {0, 0, 0};
            bool onScreen = false;   // the hit point seen by the camera
            double px = 0, py = 0;   // where (window pixels)
        };
        Answer student, reference;
        bool Differs() const;
    };

    struct Pictures {
        std::string studentFolder = "student";      // inside the page's folder
        std::string referenceFolder = "reference";
        int width = 0, height = 0;
        std::vector<ClickPair> clicks;
        std::string problem;  // why there are no pictures, or why a run failed ("" when fine)
    };

    std::string GradePageHtml(const Grade& g, const Pictures* pictures);
}
