#pragma once
// The tutorial's game, headless: a world of cubes, spheres, rotated cubes and capsules above a
// floor; a camera flown with WASD + mouse; Q toggles select mode, where a left click casts a ray
// from the mouse and selects what it hits (green); K casts a sight ray along the selected
// object's forward axis and marks what it sees (magenta); M cycles the layer mask the mouse ray
// uses; L locks the camera to the selected object; F1 resets the world, F2 the camera.
// It reads input and writes the world and Debug lines/text; it never draws (GameTechRenderer
// does), so it runs and is tested without GL.
#include "AssetDir.h"
#include "Debug.h"
#include "GameWorld.h"
#include "InputState.h"
#include "RayEvent.h"
#include "SceneFile.h"
#include "TriangleMesh.h"

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace NCL::CSC8503 {
    // The layers objects of the default world are put on (Further Work 1).
    namespace GameLayer {
        constexpr int Floor = 8;
        constexpr int Cubes = 9;
        constexpr int Spheres = 10;
        constexpr int Capsules = 11;
        constexpr int Meshes = 12;
    }

    class TutorialGame {
    public:
        // A named layer mask the M key cycles through.
        struct MaskChoice {
            const char* name;
            LayerMask mask;
        };

        static constexpr Maths::Vector4 SelectedColour{0.0f, 1.0f, 0.0f, 1.0f};  // green, as the tutorial
        static constexpr Maths::Vector4 SeenColour{1.0f, 0.0f, 1.0f, 1.0f};      // magenta
        static constexpr float RayLineSeconds = 3.0f;  // how long a cast ray stays drawn

        // `seed` fixes the world's layout: the same seed gives the same world every run. The
        // world's triangle mesh (a torus) is read from `assetDir`/Meshes/torus.obj; when that
        // fails the world is built without it and MissingAssets() says why.
        explicit TutorialGame(unsigned seed = 1234, const std::filesystem::path& assetDir = DefaultAssetDir());
        // The world and camera of a scene file (SceneFile.h) instead: F1 and F2 restore them.
        // The demo's default world is Assets/Scenes/default.json, the seeded world of seed 1234.
        explicit TutorialGame(std::shared_ptr<const SceneDescription> scene);

        // One frame: camera (when not in select mode), keys (Q toggles select mode), selection,
        // lock (L), sight ray, locked camera, on-screen text. `screenSize` is the window in
        // pixels. Debug lines and text for this frame are recorded; GameLoop runs the frame
        // around this call (camera placement, ageing Debug, taking the ray events).
        void UpdateGame(float dt, const InputState& input, const Maths::Vector2& screenSize);

        GameWorld& GetWorld() { return world; }
        const GameWorld& GetWorld() const { return world; }
        GameObject* GetSelectedObject() const { return selectionObject; }
        GameObject* GetSeenObject() const { return seenObject; }
        GameObject* GetLockedObject() const { return lockedObject; }
        bool InSelectionMode() const { return inSelectionMode; }
        const MaskChoice& GetMouseMask() const;
        // Empty when every asset loaded; else the reason (path and error) for what is missing.
        const std::string& MissingAssets() const { return missingAssets; }
        // The frame number: UpdateGame counts from 1 and stamps it on every RayEvent of its frame.
        int GetFrame() const { return frame; }
        // The object's own colour, without the selection or sight highlight (what a dump writes).
        Maths::Vector4 BaseColour(const GameObject& o) const;

        // Rays cast since the last call, oldest first; the list is emptied.
        std::vector<RayEvent> TakeRayEvents();
        // The last ray cast (mouse or sight), if any.
        const RayEvent* GetLastRayEvent() const { return hasLastEvent ? &lastEvent : nullptr; }

        // The tutorial's defaults: position (-60, 40, 60), pitch -15, yaw 315, near 0.1, far 500
        // (or the scene's camera).
        void InitCamera();
        // Clears and rebuilds the default world from the seed (or the scene); selection and lock
        // are cleared.
        void InitWorld();

        static const std::vector<MaskChoice>& MaskChoices();

    protected:
        // F1, F2, M, and Q (select mode on/off).
        void UpdateKeys(const Keyboard& keyboard);
        // The tutorial's SelectObject: in select mode, a left click casts a ray from the mouse
        // and selects what it hits (a miss clears the selection). True when something was
        // selected this frame.
        bool SelectObject(const InputState& input, const Maths::Vector2& screenSize);
        // L: locks the camera to the selection, or unlocks it.
        void UpdateLock(const Keyboard& keyboard);
        void CastSightRay();
        void UpdateLockedCamera();
        void PrintHelp() const;

        void InitMixedGridWorld(int numRows, int numCols, float rowSpacing, float colSpacing);
        GameObject* AddFloorToWorld(const Maths::Vector3& position);
        GameObject* AddSphereToWorld(const std::string& name, const Maths::Vector3& position, float radius);
        GameObject* AddCubeToWorld(const std::string& name, const Maths::Vector3& position, const Maths::Vector3& dimensions);
        GameObject* AddOBBToWorld(const std::string& name, const Maths::Vector3& position, const Maths::Vector3& dimensions,
                                  const Maths::Quaternion& orientation);
        GameObject* AddCapsuleToWorld(const std::string& name, const Maths::Vector3& position, float halfHeight,
                                      float radius);
        GameObject* AddMeshToWorld(const std::string& name, const Maths::Vector3& position, const Maths::Quaternion& orientation);
        GameObject* AddObject(std::unique_ptr<GameObject> o, const Maths::Vector4& colour);

        // The one cast path for mouse and sight rays: casts `ray` through the world (closest hit
        // with `settings`), records a RayEvent, draws the ray in `colour` for RayLineSeconds to
        // the hit point (to the far plane on a miss). Returns what it hit, or null; `collision`
        // holds the hit.
        GameObject* CastAndRecord(RayEvent::Source source, const Maths::Vector2& pixel, const Ray& ray,
                                  const RaycastSettings& settings, const Maths::Vector4& colour, RayCollision& collision);
        void SetSelected(GameObject* o);
        void SetSeen(GameObject* o);
        void RefreshColour(GameObject* o);

        GameWorld world;
        unsigned seed;
        std::shared_ptr<const SceneDescription> scene;   // null: the seeded world
        std::string torusPath;
        std::shared_ptr<const TriangleMesh> torusMesh;
        std::string missingAssets;
        int frame = 0;  // the current (latest) UpdateGame, from 1; 0 before the first
        bool inSelectionMode = false;
        size_t maskIndex = 0;

        GameObject* selectionObject = nullptr;
        GameObject* seenObject = nullptr;
        GameObject* lockedObject = nullptr;
        Maths::Vector3 lockedOffset{0.0f, 14.0f, 20.0f};
        float selectionDistance = 0.0f;

        std::unordered_map<const GameObject*, Maths::Vector4> baseColours;  // colour before highlighting
        std::vector<RayEvent> pendingEvents;
        RayEvent lastEvent;
        bool hasLastEvent = false;
    };
}
