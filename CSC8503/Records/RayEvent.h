#pragma once
#include "Vector2.h"
#include "Ray.h"
#include "RaycastSettings.h"

#include <string>

namespace NCL::CSC8503 {
    // One ray the game cast, as the demo logs it (events.jsonl): where it came from, the ray, the
    // query settings, and what it hit. Plain data, copied out of the game each frame.
    struct RayEvent {
        enum class Source { Mouse, Sight };

        int frame = 0;  // the game update that cast it, from 1 (TutorialGame::GetFrame); the demo's
                        // one frame numbering: events.jsonl, the report and JUnit
        Source source = Source::Mouse;
        Maths::Vector2 mousePixel;  // Source::Mouse only: the pixel clicked (top-left origin)
        Ray ray;
        float maxDistance = 0.0f;
        LayerMask layerMask = 0;
        bool hitFromInside = false;

        bool hit = false;  // the fields below are meaningful only when hit
        std::string objectName;
        int objectID = -1;
        int objectLayer = 0;
        RayCollision collision;  // distance, world point and normal; node is not kept
    };

    inline const char* RayEventSourceName(RayEvent::Source s) { return s == RayEvent::Source::Mouse ? "mouse" : "sight"; }
}
