#pragma once
// The world and the rays as JSON, for --dump-scene and events.jsonl (schemas in the README), so
// anyone can check a pick independently of this program.
#include "GameWorld.h"
#include "Vector2.h"
#include "RayEvent.h"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <functional>

namespace NCL::CSC8503 {
    struct SceneJsonOptions {
        // Mesh volumes name their OBJ file relative to this folder (the dump's own folder, so
        // that the dump reloads with --scene); empty: as the volume holds it (absolute).
        std::filesystem::path relativeTo;
        // The colour written for an object; unset: GameObject::GetColour. The demo writes each
        // object's own colour, not its selection highlight.
        std::function<Maths::Vector4(const GameObject&)> colour;
    };

    // {"camera": {...}, "objects": [...]}: camera position, pitch, yaw, fov, near, far and the
    // viewport in pixels; every object with name, id, layer, active, volume (type and its
    // dimensions, a mesh's OBJ file, or null), position, orientation (x, y, z, w), scale and
    // colour. The format scene files read back (SceneFile.h, Assets/Scenes/scene.schema.json).
    nlohmann::json SceneToJson(const GameWorld& world, const Maths::Vector2& viewport,
                               const SceneJsonOptions& options = {});

    // One ray event: frame, source ("mouse"/"sight"), mouse pixel (mouse rays only), ray origin
    // and direction, the settings used, and the hit (object name, id, layer, distance, point,
    // normal) or null on a miss.
    nlohmann::json RayEventToJson(const RayEvent& e);
}
