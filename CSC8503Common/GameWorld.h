#pragma once
#include "Camera.h"
#include "GameObject.h"
#include "Ray.h"
#include "RaycastSettings.h"

#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace NCL::CSC8503 {
    using GameObjectFunc = std::function<void(GameObject*)>;

    // Owns the objects of a scene and the main camera, and answers ray queries over them.
    class GameWorld {
    public:
        GameWorld() = default;
        ~GameWorld();
        GameWorld(const GameWorld&) = delete;
        GameWorld& operator=(const GameWorld&) = delete;

        // Deletes every object. IDs are not reused: the counter keeps counting.
        void Clear();

        // Takes ownership, assigns the next world ID and returns the object. nullptr is ignored.
        GameObject* AddGameObject(std::unique_ptr<GameObject> o);
        GameObject* AddGameObject(GameObject* o);  // tutorial form: takes ownership of `o`
        // Gives ownership back (the object's ID becomes -1); nullptr if `o` is not in this world.
        // Discarding the result deletes the object.
        std::unique_ptr<GameObject> RemoveGameObject(GameObject* o);

        void OperateOnContents(const GameObjectFunc& f) const;
        std::span<const std::unique_ptr<GameObject>> GetObjects() const { return gameObjects; }
        size_t GetObjectCount() const { return gameObjects.size(); }
        // The object with this world ID, or nullptr.
        GameObject* GetObjectByID(int worldID) const;

        Camera& GetMainCamera() { return mainCamera; }
        const Camera& GetMainCamera() const { return mainCamera; }

        // ---- Ray queries. Every one skips invalid rays, inactive objects, objects without a
        // volume, objects whose layer is not in the mask and objects on the ignore list. On a hit
        // RayCollision::node is the GameObject*. ----------------------------------------------

        // The tutorial's signature. closestObject = true: the nearest hit; false: the first hit
        // found (any). `ignore` may be nullptr. Uses every layer (AllLayers), as the tutorial
        // had no layers, and never hits from inside. Returns false and leaves `closestCollision`
        // untouched on a miss. Fixes the tutorial's first-hit mode, which returned the right
        // object with an empty hit point and distance.
        bool Raycast(const Ray& r, RayCollision& closestCollision, bool closestObject = false,
                     GameObject* ignore = nullptr) const;

        // The nearest hit within settings.maxDistance; ties go to the lower world ID.
        bool RaycastClosest(const Ray& r, RayCollision& closest, const RaycastSettings& settings = {}) const;
        // True when anything is hit within range; `hit` is one such hit (unspecified which).
        bool RaycastAny(const Ray& r, RayCollision& hit, const RaycastSettings& settings = {}) const;
        // Every object hit within range, nearest first, ties by world ID; `hits` is replaced.
        // Returns hits.size().
        size_t RaycastAll(const Ray& r, std::vector<RayCollision>& hits, const RaycastSettings& settings = {}) const;

        // The tutorial's exhaustive loop over every object, kept as the reference that every faster
        // path is checked against. Fills `hits` (replaced) with: the nearest hit (Closest), one hit
        // (Any) or all hits sorted (All); returns hits.size().
        size_t RaycastExhaustive(const Ray& r, const RaycastSettings& settings, RaycastMode mode,
                                 std::vector<RayCollision>& hits) const;

    protected:
        std::vector<std::unique_ptr<GameObject>> gameObjects;
        Camera mainCamera;
        int worldIDCounter = 0;
    };
}
