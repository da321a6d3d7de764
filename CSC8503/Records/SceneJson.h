#pragma once
// The world and the rays as JSON, for --dump-scene and events.jsonl (schemas in the README), so
// anyone can check a pick independently of this program.
#include "GameWorld.h"
#include "Vector2.h"
#include "RayEvent.h"

#include <nlohmann/json_fwd.hpp>

namespace NCL::CSC8503 {
    // {"camera": {...}, "objects": [...]}: camera position, pitch, yaw, fov, near, far and the
    // viewport in pixels; every object with name, id, layer, active, volume (type and its
    // dimensions, or null), position, orientation (x, y, z, w) and scale.
    nlohmann::json SceneToJson(const GameWorld& world, const Maths::Vector2& viewport);

    // One ray event: frame, source ("mouse"/"sight"), mouse pixel (mouse rays only), ray origin
    // and direction, the settings used, and the hit (object name, id, layer, distance, point,
    // normal) or null on a miss.
    nlohmann::json RayEventToJson(const RayEvent& e);
}
