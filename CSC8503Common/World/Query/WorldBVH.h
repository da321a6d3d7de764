#pragma once
// The ray acceleration structure behind GameWorld's queries: a BVH8 (BVH.h) over the objects'
// world bounds (WorldBounds.h), kept current as they change, with each slot's copy of what a shape
// test needs, so that its hits are bit-identical to GameWorld::RaycastExhaustive. Tracking and
// building in WorldBVH.cpp; the queries in WorldBVHQuery.cpp, on the path RayQueryPath.h chose.
#include "BVH.h"
#include "PlainShape.h"
#include "Ray.h"
#include "RaycastSettings.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace NCL::CSC8503 {
    class GameObject;

    namespace WorldBVHDetail {
        // What a leaf test needs of one slot's object, in one cache line, stored in slot order: the
        // volume's plain shape (copied by Update()) and the filtered values (copied at once by
        // RefreshFilters). The ignore list compares the object pointer.
        struct alignas(64) SlotShape {
            PlainShape shape;
            GameObject* object = nullptr;  // nullptr for padding or removed
            uint32_t filterBits = 0;  // LayerBit(layer) when active, else 0
            int32_t worldID = -1;
        };
        static_assert(sizeof(SlotShape) == 64, "one cache line per slot");

        // Copies the object's filtered values (active flag and layer, world ID) into its slot.
        void CopyFilters(const GameObject& o, SlotShape& s);

        // What one counted query did (WorldBVH::ClosestCounted): its walks' nodes, leaf blocks and
        // slots whose box the ray passed, and the shape tests run (slots that passed the filter,
        // objects of the always list included).
        struct QueryCounters {
            BVH8::TraversalCounters walk;
            uint32_t shapeTests = 0;
        };

        // What a query reads, for the per-instruction-set query paths (QueryPathTable.h): the
        // trees and their shape records in slot order, and the objects tested by every ray.
        struct QueryData {
            const BVH8* mainTree;
            const SlotShape* mainShapes;
            const BVH8QuantisedNode* mainQuantised;  // mainTree's nodes quantised, or nullptr: walk its own
            const BVH8* deltaTree;
            const SlotShape* deltaShapes;
            std::span<GameObject* const> always;
            // Whether a walk starts loading a leaf block's shape records as soon as the ray passes
            // the block's box in its parent.
            bool prefetchShapes = false;
        };
        // Past this size of the main tree and its shape records, the 8-lane walks read the
        // quantised nodes (half the bytes) and prefetch shape records early (prefetchShapes);
        // below it everything stays in the core's own caches, where decoding and early loads
        // cost more than they save (docs/performance.md).
        inline constexpr size_t LargeStructureBytes = size_t{2} << 20;
    }

    // Where an object lives (its Tracking entry, by the object's world handle, as Jolt's broad
    // phase tracks bodies; the object never sees it): Main, a slot of the tree built over every
    // object at the last full rebuild; Delta, a slot of a small second tree over the objects added
    // or changed out of Always or Parked since; Always, objects without a finite box, tested by
    // every ray; Parked, objects without a volume. Update() refits the dirty main slots, rebuilds
    // the delta tree, and rebuilds everything when the main tree has degraded (SAH cost past 1.6x
    // its build's) or too much lives outside it (delta past max(64, n/16) objects, removed slots
    // past n/4).
    //
    // Threads: the queries are const and touch nothing shared; Update() must not run while
    // another thread queries (GameWorld serialises its lazy updates with a mutex).
    class WorldBVH {
    public:
        struct Stats {
            size_t mainObjects = 0;
            size_t deltaObjects = 0;
            size_t alwaysObjects = 0;
            size_t nodes = 0;
            size_t quantisedNodes = 0;  // main tree nodes the 8-lane walks read quantised (0 below LargeStructureBytes)
            size_t bytes = 0;       // treeBytes + slotBytes
            size_t treeBytes = 0;   // both trees: nodes, leaf boxes, parent links, refit bookkeeping
            size_t slotBytes = 0;   // per-slot shape copies (64 B each, padding slots included), object lists, tracking
            float sahCost = 0.0f;
            float builtSahCost = 0.0f;
            uint64_t fullBuilds = 0;
            uint64_t refits = 0;
        };

        WorldBVH() = default;
        WorldBVH(const WorldBVH&) = delete;
        WorldBVH& operator=(const WorldBVH&) = delete;

        // Registers an object just added to the world (it goes to the delta set). Its world
        // handle (GameObject::GetWorldHandle) indexes the tracking table and must be unique among
        // the registered objects.
        void Add(GameObject& o);
        // Unregisters it; the object may then be deleted.
        void Remove(GameObject& o);
        // Unregisters every object and empties.
        void Clear();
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
        // Closest, on the same path and walk, adding what it did to `counters` (for measurements;
        // the timed queries count nothing).
        bool ClosestCounted(const Ray& r, const RaycastSettings& settings, RayCollision& closest,
                            WorldBVHDetail::QueryCounters& counters) const;
        // Appends every hit, sorted by (distance, world ID).
        void All(const Ray& r, const RaycastSettings& settings, std::vector<RayCollision>& hits) const;
        // Closest for each of up to PacketRays rays, all valid, at once: one traversal for the
        // packet when the rays are coherent (the same direction signs, within 0.05 rad of each
        // other), else one walk per ray, interleaved when `interleave` (InterleavedQuery.inl); the
        // answers are Closest's bit for bit either way. hit[i] is 1 or 0; out[i] is written only on
        // a hit. A batch takes `interleave` once from InterleaveBatches().
        static constexpr size_t PacketRays = 16;
        void ClosestPacket(std::span<const Ray> rays, const RaycastSettings& settings, bool interleave,
                           RayCollision* out, uint8_t* hit) const;
        // Closest for each of up to TileRays rays, all valid, at once: one traversal for the whole
        // run when it is a coherent screen tile (more than PacketRays rays, the same direction
        // signs, within 0.05 rad of each other; TileQuery.inl), else ClosestPacket on each run of
        // PacketRays. The answers are Closest's bit for bit; hit and out as ClosestPacket's. True
        // when the run was walked as one tile.
        static constexpr size_t TileRays = 64;
        bool ClosestTile(std::span<const Ray> rays, const RaycastSettings& settings, bool interleave,
                         RayCollision* out, uint8_t* hit) const;
        // ClosestTile, adding what it did to `counters`: for a tile its nodes and leaf blocks (once
        // for the tile), the (ray, box) pairs that passed and the shape tests; a run that is not a
        // tile as ClosestCounted one ray at a time. For measurements.
        bool ClosestTileCounted(std::span<const Ray> rays, const RaycastSettings& settings, RayCollision* out,
                                uint8_t* hit, WorldBVHDetail::QueryCounters& counters) const;
        // Whether a batch's incoherent packets walk interleaved: GetBatchInterleave()
        // (RayQueryPath.h), Auto deciding by the size of the main tree and its shape records.
        bool InterleaveBatches() const;

        Stats GetStats() const;

    private:
        enum Where : uint8_t { None = 0, Main = 1, Delta = 2, Always = 3, Parked = 4 };

        // The structure's bookkeeping of one object, by world handle, in 4 bytes: slot in the
        // main or delta tree, or position in `always` (slots stay below 2^28, four per object at
        // most, for any world GameWorld accepts); where; whether a main slot is queued in dirtyMain.
        struct Tracking {
            uint32_t index : 28 = 0;
            uint32_t where : 3 = None;
            uint32_t dirty : 1 = 0;
        };
        static_assert(sizeof(Tracking) == 4, "one word per object");

        using SlotShape = WorldBVHDetail::SlotShape;
        static SlotShape MakeSlot(const GameObject& o);

        Tracking& Track(const GameObject& o);
        void FullRebuild(std::span<const std::unique_ptr<GameObject>> objects);
        void RebuildDelta();
        void Detach(GameObject& o);  // takes the object out of wherever it lives
        void Place(GameObject& o, Where w, uint32_t index);
        void PushDelta(GameObject& o);
        void PushAlways(GameObject& o);

        // Sets queryData and mainBytes from the arrays; at the end of every Update() and Clear().
        void PublishQueryData();

        std::vector<Tracking> tracking;  // by world handle
        BVH8 mainTree;
        // mainTree's nodes quantised past LargeStructureBytes, else empty: remade in full after a
        // full rebuild, else along the parent chains of the leaf blocks the last refit changed.
        std::vector<BVH8QuantisedNode> mainQuantised;
        std::vector<uint32_t> refitLeaves;  // the last refit's leaf blocks (Update to PublishQueryData)
        bool refitAll = false;              // the last refit changed too many to follow one by one
        uint64_t quantisedAtBuild = 0;      // fullBuilds when mainQuantised was last made in full
        std::vector<SlotShape> mainShapes;  // slot -> shape and object; object nullptr for padding or removed
        BVH8 deltaTree;
        std::vector<GameObject*> deltaObjects;  // slot -> object (after the last delta build) then new ones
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
        // What the queries read, as of the last Update() or Clear().
        WorldBVHDetail::QueryData queryData{&mainTree, nullptr, nullptr, &deltaTree, nullptr, {}};
        size_t mainBytes = 0;  // the main tree and its shape records, as of the last Update() or Clear()

        std::vector<BVHBox> scratchBoxes;
        std::vector<GameObject*> scratchObjects;
        std::vector<uint32_t> scratchOrder;
        std::vector<uint32_t> scratchSlotOf;
    };
}
