#include "GameLoop.h"

#include "Debug.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

GameLoop::GameLoop(TutorialGame& game, const Vector2& screenSize) : game(game), screenSize(screenSize) {
    Debug::Clear();
}

const std::vector<RayEvent>& GameLoop::Step(float dt, const InputState& input, const std::optional<CameraPlacement>& camera) {
    if (frames > 0) {
        Debug::UpdateRenderables(lastDt);
    }
    if (camera) {
        game.GetWorld().GetMainCamera().SetPosition(camera->position).SetPitch(camera->pitch).SetYaw(camera->yaw);
    }
    game.UpdateGame(dt, input, screenSize);
    events = game.TakeRayEvents();
    lastDt = dt;
    ++frames;
    return events;
}
