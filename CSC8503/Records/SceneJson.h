#pragma once
// The world and the rays as JSON, for --dump-scene and events.jsonl (schemas in
// docs/run-outputs.md), so anyone can check a pick independently of this program.
#include "GameWorld.h"
#include "Vector2.h"
#include "RayEvent.h"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <functional>

namespace NCL::CSC8503 {
    struct SceneJsonOptions {
        // Mesh OBJ files are written relative to this folder (the dump's); empty: as held.
        std::filesystem::path relativeTo;
        // The colour written for an object; unset: GameObject::GetColour.
        std::function<Maths::Vector4(const GameObject&)> colour;
    };

    // {"camera": {...}, "objects": [...]}: the camera with its viewport in pixels, every object
    // in world order; the format SceneFile.h reads back (Assets/Scenes/scene.schema.json).
    nlohmann::json SceneToJson(const GameWorld& world, const Maths::Vector2& viewport,
                               const SceneJsonOptions& options = {});

    // A volume's file path as SceneToJson writes it: relative to `relativeTo` (made absolute)
    // when both are absolute paths on one root, else as held. JSON text is UTF-8: for each byte of
    // a path that is not, SceneToJson writes U+FFFD (and the dump does not reload).
    std::string SceneFilePath(const std::string& path, const std::filesystem::path& relativeTo);

    // One ray event (an events.jsonl line): frame, source, mouse pixel, origin, direction, the
    // settings and the hit, or null on a miss.
    nlohmann::json RayEventToJson(const RayEvent& e);
}
