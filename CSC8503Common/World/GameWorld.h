#pragma once
#include "Camera.h"
#include "GameObject.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "Vector2.h"
#include "WorldBVH.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace NCL::CSC8503 {
    using GameObjectFunc = std::function<void(GameObject*)>;

    // Owns the objects of a scene and the main camera, and answers ray queries over them. It
    // observes the objects it owns (GameObjectObserver) and forwards their changes to its
    // acceleration structure; each object gets a dense world handle for that structure's
    // bookkeeping, reused after the object leaves.
    class GameWorld : private GameObjectObserver {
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

        // ---- Ray queries. RaycastClosest, RaycastAny, RaycastAll, Raycast and the batch go through
        // a bounding volume hierarchy over the objects' world bounds (WorldBVH.h) and give exactly
        // the answers of RaycastExhaustive: same objects, bit-identical hits. Changes to objects
        // (Transform setters, SetBoundingVolume, add, remove, clear) mark it dirty and the next
        // query refits or rebuilds it first, so no answer is ever stale.
        //
        // Threads: queries are const and may run concurrently from several threads, as long as no
        // thread changes the world meanwhile (the usual const contract); a query that finds the
        // structure dirty updates it under a mutex, the others wait. Call
        // UpdateAccelerationStructure() after a batch of changes to keep that cost out of the
        // queries. Every one skips invalid rays, inactive objects, objects without a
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
        // path is checked against: its filter and its tie rule are written out in it, sharing no
        // code with the acceleration structure's. Fills `hits` (replaced) with: the nearest hit (Closest), one hit
        // (Any) or all hits sorted (All); returns hits.size().
        size_t RaycastExhaustive(const Ray& r, const RaycastSettings& settings, RaycastMode mode,
                                 std::vector<RayCollision>& hits) const;

        // Every ray nearest hit, as RaycastClosest one at a time: out[i] and hit[i] answer rays[i]
        // (hit[i] = 1 and out[i] written on a hit; hit[i] = 0 and out[i] untouched on a miss). The
        // rays are shared over `threads` threads (0: std::thread::hardware_concurrency(); batches
        // under 1024 rays run on the calling thread). out and hit must hold rays.size() entries
        // (asserted; in release only the rays that fit are answered). A run of 64 consecutive rays
        // that is a coherent screen tile (8x8 pixels, RaycastPixels' order) shares one traversal
        // (WorldBVH::ClosestTile), as does each coherent run of 16 (a 4x4 tile, or 16 pixels of a
        // row; WorldBVH::ClosestPacket); answers are the same bit for bit.
        void RaycastClosestBatch(std::span<const Ray> rays, std::span<RayCollision> out, std::span<uint8_t> hit,
                                 const RaycastSettings& settings = {}, int threads = 0) const;
        // The closest hit of the ray through the centre of every pixel of the rectangle [x0, x0 +
        // width) x [y0, y0 + height) of a window of `screenSize` seen by `camera` (BuildRayFromMouse
        // at (x + 0.5, y + 0.5)), into out and hit in row order (width * height entries each;
        // asserted). The rays are cast as 8x8 tiles of four 4x4 quads, one packet each
        // (WorldBVH::ClosestTile), over `threads` as RaycastClosestBatch; each answer is RaycastClosest's for its ray.
        void RaycastPixels(const Camera& camera, const Maths::Vector2& screenSize, int x0, int y0, int width, int height,
                           std::span<RayCollision> out, std::span<uint8_t> hit, const RaycastSettings& settings = {},
                           int threads = 0) const;

        // Brings the acceleration structure up to date now (every query otherwise does it first
        // when needed).
        void UpdateAccelerationStructure() { EnsureAccelerationStructure(); }
        WorldBVH::Stats GetAccelerationStats() const;

    protected:
        void EnsureAccelerationStructure() const;
        void OnBoundsChanged(GameObject& o) override { accel.MarkDirty(o); }
        void OnFiltersChanged(GameObject& o) override { accel.RefreshFilters(o); }

        std::vector<std::unique_ptr<GameObject>> gameObjects;
        std::vector<uint32_t> freeHandles;  // world handles of removed objects, for reuse
        uint32_t nextHandle = 0;
        Camera mainCamera;
        int worldIDCounter = 0;
        mutable WorldBVH accel;
        mutable std::mutex accelMutex;
    };
}
