#pragma once
// The one owner of a frame of TutorialGame (the demo, render-scene, the tests). A frame: (1) the
// previous frame's Debug lines and text are aged by its dt; (2) the frame's camera placement, if
// any, is applied; (3) TutorialGame::UpdateGame; (4) its rays are taken. Between two Steps the
// Debug output is whole: draw it then. Debug is process-wide, so the constructor clears it; the
// input's frame state stays with whoever feeds the input.
#include "InputState.h"
#include "RayEvent.h"
#include "TutorialGame.h"
#include "Vector2.h"
#include "Vector3.h"

#include <optional>
#include <vector>

namespace NCL::CSC8503 {
    // Where a frame puts the main camera before the game runs: position, pitch and yaw in degrees.
    struct CameraPlacement {
        Maths::Vector3 position;
        float pitch = 0.0f;
        float yaw = 0.0f;
    };

    class GameLoop {
    public:
        // Starts a run of `game` (which must outlive the loop) in a window of `screenSize` pixels;
        // clears Debug.
        GameLoop(TutorialGame& game, const Maths::Vector2& screenSize);
        GameLoop(const GameLoop&) = delete;
        GameLoop& operator=(const GameLoop&) = delete;

        // One frame (steps 1-4 above). Returns the rays cast in it, oldest first; the list is
        // valid until the next Step.
        const std::vector<RayEvent>& Step(float dt, const InputState& input,
                                          const std::optional<CameraPlacement>& camera = std::nullopt);

        // The window size UpdateGame is given from the next Step on (the script's `window`).
        void SetScreenSize(const Maths::Vector2& size) { screenSize = size; }
        const Maths::Vector2& ScreenSize() const { return screenSize; }
        // Frames stepped since the loop started.
        int FramesRun() const { return frames; }

    private:
        TutorialGame& game;
        Maths::Vector2 screenSize;
        int frames = 0;
        float lastDt = 0.0f;  // the dt of the frame whose Debug output is still whole
        std::vector<RayEvent> events;
    };
}
