#pragma once
// Scene files (--scene FILE.json, the --dump-scene format): every rule of
// Assets/Scenes/scene.schema.json and those a schema cannot state (unique names, unit
// quaternions, the OBJ files). Errors name the place: `scene.json:3:17: ...` for syntax,
// `scene.json: /objects/3/volume/radius: must be > 0, got -1` for a rule. Objects are converted
// while parsing, so no whole JSON tree is held and a file past MaxObjects stops there.
#include "CollisionVolume.h"
#include "GameWorld.h"
#include "Quaternion.h"
#include "TriangleMesh.h"
#include "Vector3.h"
#include "Vector4.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace NCL::CSC8503 {
    struct SceneLimits {
        static constexpr std::size_t MaxObjects = 2'000'000;          // objects in one scene
        static constexpr std::uintmax_t MaxFileBytes = 1ull << 30;    // 1 GiB
        static constexpr std::size_t MaxNameBytes = 255;              // object names, 1..this
        static constexpr float MaxSize = 1.0e6f;                      // volume sizes in (0, MaxSize]
        static constexpr float UnitTolerance = 1.0e-3f;               // | |q| - 1 | for orientations
        static constexpr std::size_t StopCheckObjects = 1024;         // objects between stop checks
    };

    struct SceneVolume {
        VolumeType type = VolumeType::Invalid;  // Invalid: "volume": null, the object has none
        Maths::Vector3 halfDimensions;          // AABB, OBB
        float radius = 0.0f;                    // Sphere, Capsule
        float halfHeight = 0.0f;                // Capsule: centre to tip, >= radius
        std::string obj;                        // Mesh: the OBJ path, absolute and normalised
        bool cullBackFaces = false;             // Mesh
        std::shared_ptr<const TriangleMesh> mesh;   // Mesh: loaded, shared by every use of the file
    };

    struct SceneObject {
        std::string name;
        int layer = 0;                          // 0..31
        bool active = true;
        SceneVolume volume;
        Maths::Vector3 position;
        Maths::Quaternion orientation;          // unit ("orientation" or "euler" in the file)
        Maths::Vector3 scale{1.0f, 1.0f, 1.0f};
        Maths::Vector4 colour{1.0f, 1.0f, 1.0f, 1.0f};
    };

    // The tutorial's camera (TutorialGame::InitCamera) unless the file says otherwise.
    struct SceneCamera {
        Maths::Vector3 position{-60.0f, 40.0f, 60.0f};
        float pitch = -15.0f;
        float yaw = 315.0f;
        float fov = 45.0f;
        float nearPlane = 0.1f;
        float farPlane = 500.0f;
    };

    struct SceneDescription {
        SceneCamera camera;
        std::vector<SceneObject> objects;   // in file order: world IDs follow it
    };

    struct SceneLoadResult {
        std::string error;      // empty on success, else one line naming the place
        bool stopped = false;   // the stop check ended the load (`error` says where)
        SceneDescription scene;
        bool Ok() const { return error.empty(); }
    };

    // Asked every SceneLimits::StopCheckObjects objects while a scene loads; true ends the load
    // there (a SIGINT or SIGTERM during a long load). Empty: never asked.
    using SceneStopCheck = std::function<bool()>;

    // Reads and checks a scene file; OBJ paths are relative to the file's folder.
    SceneLoadResult LoadSceneFile(const std::filesystem::path& path, const SceneStopCheck& stop = {});
    // The same from text; `fileName` names it in messages, `baseDir` resolves OBJ paths.
    SceneLoadResult ParseScene(std::string_view text, const std::string& fileName,
                               const std::filesystem::path& baseDir, const SceneStopCheck& stop = {});

    // Adds the scene's objects to `world` in order (volume, transform, colour, layer, active);
    // the camera is PlaceSceneCamera's.
    void AddSceneToWorld(const SceneDescription& scene, GameWorld& world);
    void PlaceSceneCamera(const SceneCamera& camera, Camera& out);
}
