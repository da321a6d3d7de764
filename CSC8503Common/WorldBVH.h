#pragma once
// The ray acceleration structure behind GameWorld's queries: a BVH4 (BVH.h) over the world-space
// bounds of the objects, kept current as they change.
//
// Where an object lives:
//  - Main: a slot of the main tree (built over every object at the last full rebuild);
//  - Delta: a slot of a small second tree over the objects added (or changed out of Parked or
//    Always) since then, rebuilt whenever its set changes;
//  - Always: objects whose bounds cannot be boxed (non-finite or negative sizes or transform, or a
//    volume type without a bound here): tested by every ray, as the exhaustive loop would;
//  - Parked: objects without a volume, which no ray can hit (the next change moves them to Delta).
// Changes arrive through MarkDirty (GameObject's notifications), Add, Remove and Clear; Update()
// then refits the dirty main slots, rebuilds the delta tree, and rebuilds everything when the
// main tree has degraded (SAH cost past 1.6x its build's) or too much lives outside it (delta past
// max(64, n/16) objects, removed slots past n/4).
//
// Exactness: every primitive test is one of CollisionDetection's shape tests, on the slot's copy
// of the object's values (SlotShape: the plain-number forms, which the Transform forms forward
// to) or on the live object (other volume types), with the same filters and seeds as
// GameWorld::RaycastExhaustive, so hits are bit-identical to it.
// The boxes only prune, and are grown so that they never prune a hit the shape test would report
// (see WorldBounds in WorldBVH.cpp and the ray margin in BVHRay).
//
// Threads: the query functions are const and touch nothing shared; Update() is not, and must not
// run while another thread queries (GameWorld serialises its lazy updates with a mutex).
#include "BVH.h"
#include "Maths/Quaternion.h"
#include "Maths/Vector3.h"
#include "Ray.h"
#include "RaycastSettings.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace NCL::CSC8503 {
    class GameObject;

    class WorldBVH {
    public:
        struct Stats {
            size_t mainObjects = 0;
            size_t deltaObjects = 0;
            size_t alwaysObjects = 0;
            size_t nodes = 0;
            size_t bytes = 0;       // treeBytes + slotBytes
            size_t treeBytes = 0;   // both trees: nodes, leaf boxes, parent links, refit bookkeeping
            size_t slotBytes = 0;   // per-slot shape copies (64 B each, padding slots included) and object lists
            float sahCost = 0.0f;
            float builtSahCost = 0.0f;
            uint64_t fullBuilds = 0;
            uint64_t refits = 0;
        };

        WorldBVH() = default;
        ~WorldBVH();
        WorldBVH(const WorldBVH&) = delete;
        WorldBVH& operator=(const WorldBVH&) = delete;

        // Registers an object just added to the world (it goes to the delta set).
        void Add(GameObject& o);
        // Unregisters it; the object may then be deleted.
        void Remove(GameObject& o);
        // Unregisters every object of `objects` (the world's, about to be deleted) and empties.
        void Clear(std::span<const std::unique_ptr<GameObject>> objects);
        // The object's bounds may have changed.
        void MarkDirty(GameObject& o);
        // The object's active flag, layer or world ID changed: its slot copy is updated now.
        void RefreshFilters(GameObject& o);

        bool NeedsUpdate() const { return needsUpdate.load(std::memory_order_acquire); }
        // Brings the trees up to date. `objects` is every object of the world in world-ID order
        // (the order full rebuilds take them in).
        void Update(std::span<const std::unique_ptr<GameObject>> objects);

        // The queries, on an up-to-date structure; contracts as GameWorld's. The ray is valid and
        // settings.maxDistance >= 0 (GameWorld checks).
        bool Closest(const Ray& r, const RaycastSettings& settings, RayCollision& closest) const;
        bool Any(const Ray& r, const RaycastSettings& settings, RayCollision& hit) const;
        // Appends every hit, then sorts the list by (distance, world ID).
        void All(const Ray& r, const RaycastSettings& settings, std::vector<RayCollision>& hits) const;

        Stats GetStats() const;

        // The filters of every world query (GameWorld.h): active, has a volume, layer in the mask,
        // not on the ignore list.
        static bool PassesFilters(const GameObject& o, const RaycastSettings& settings);

    private:
        enum Where : uint8_t { None = 0, Main = 1, Delta = 2, Always = 3, Parked = 4 };

        // What a leaf test needs of one slot's object, copied from it whenever it changes (the
        // object's change notifications, applied by Update()), stored in slot order next to the
        // tree so that a test reads one cache line instead of the object, its Transform and its
        // volume. Sphere, AABB and OBB are tested from these copies through the plain-number
        // forms of CollisionDetection's shape tests (bit-identical to the Transform forms);
        // other volume types are tested on the live object. The active flag and the layer are
        // copied as one mask (0 when inactive), refreshed at once by GameObject's setters
        // (RefreshFilters), as is the world ID for tie-breaking; the ignore list compares
        // the object pointer.
        enum ShapeKind : uint32_t { NoShape = 0, SphereShape, AABBShape, OBBShape, LiveShape };
        struct alignas(64) SlotShape {
            Maths::Vector3 position;
            uint32_t kind = NoShape;
            Maths::Vector3 halfSizes;  // AABB, OBB
            float radius = 0.0f;       // sphere
            Maths::Quaternion orientation;  // OBB
            GameObject* object = nullptr;  // nullptr for padding or removed
            uint32_t filterBits = 0;  // LayerBit(layer) when active, else 0
            int32_t worldID = -1;
        };
        static_assert(sizeof(SlotShape) == 64, "one cache line per slot");
        static void CopyFilters(const GameObject& o, SlotShape& s);
        static SlotShape MakeShape(GameObject& o);
        static bool TestShape(const Ray& r, const SlotShape& s, RayCollision& c, bool hitFromInside);

        void FullRebuild(std::span<const std::unique_ptr<GameObject>> objects);
        void RebuildDelta();
        void Detach(GameObject& o);  // takes the object out of wherever it lives
        void Place(GameObject& o, Where w, uint32_t index);
        void PushDelta(GameObject& o);
        void PushAlways(GameObject& o);

        template <class Visit>
        bool Visit(const Ray& r, float& tmax, Visit&& visit) const;

        BVH4 mainTree;
        std::vector<SlotShape> mainSlots;  // slot -> shape and object; object nullptr for padding or removed
        BVH4 deltaTree;
        std::vector<GameObject*> deltaSlots;  // slot -> object (after the last delta build) then new ones
        std::vector<SlotShape> deltaShapes;   // slot -> shape, as of the last delta build
        std::vector<GameObject*> always;
        std::vector<uint32_t> dirtyMain;      // main slots whose object changed

        size_t mainLive = 0;
        size_t mainRemoved = 0;
        size_t deltaLive = 0;
        size_t refitsSinceCheck = 0;
        bool deltaChanged = false;
        uint64_t fullBuilds = 0;
        uint64_t refitCount = 0;
        std::atomic<bool> needsUpdate{false};

        std::vector<BVHBox> scratchBoxes;
        std::vector<GameObject*> scratchObjects;
        std::vector<uint32_t> scratchOrder;
        std::vector<SlotShape> scratchShapes;
        std::vector<uint32_t> scratchSlotOf;
    };
}
