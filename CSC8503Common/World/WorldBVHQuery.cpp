#include "WorldBVH.h"

#include "CollisionVolume.h"
#include "GameObject.h"
#include "RayCollectors.h"
#include "RayPrimitives.h"
#include "WorldBVHQueryPaths.h"
#include "WorldBounds.h"

#if NCL_BVH_SSE2
#include <xmmintrin.h>
#endif

using namespace NCL::CSC8503;

void WorldBVHDetail::CopyFilters(const GameObject& o, SlotShape& s) {
    s.filterBits = o.IsActive() ? LayerBit(o.GetLayer()) : 0u;
    s.worldID = o.GetWorldID();
}

WorldBVH::SlotShape WorldBVH::MakeSlot(const GameObject& o) {
    SlotShape s;
    s.object = const_cast<GameObject*>(&o);
    CopyFilters(o, s);
    if (const CollisionVolume* v = o.GetBoundingVolume()) {
        s.shape = v->MakePlainShape(o.GetConstTransform());
    }
    return s;
}

WorldBVHDetail::QueryData WorldBVH::Data() const {
    const BatchInterleave mode = GetBatchInterleave();
    const bool big = mainTree.MemoryBytes() + mainSlots.size() * sizeof(SlotShape) > BatchInterleaveAutoBytes;
    return {&mainTree, mainSlots.data(), &deltaTree, deltaShapes.data(), always,
            mode == BatchInterleave::Always || (mode == BatchInterleave::Auto && big)};
}

// The baseline path: BVH.h's traversal with its 4-lane tests (SSE2, or plain C++).
namespace NCL::CSC8503::WorldQueryBaseline {
    using Lanes = BVHDetail::RayLanes;
#include "WorldBVHQuery.inl"
#include "WorldBVHInterleave.inl"
#include "WorldBVHPacket.inl"
}

const WorldBVHDetail::QueryPathFunctions WorldBVHDetail::BaselinePath{
    &WorldQueryBaseline::Closest, &WorldQueryBaseline::Any, &WorldQueryBaseline::All,
    &WorldQueryBaseline::ClosestPacket};

bool WorldBVH::Closest(const Ray& r, const RaycastSettings& settings, RayCollision& closest) const {
    return WorldBVHDetail::ActiveQueryPath().closest(Data(), r, settings, closest);
}

bool WorldBVH::Any(const Ray& r, const RaycastSettings& settings, RayCollision& hit) const {
    return WorldBVHDetail::ActiveQueryPath().any(Data(), r, settings, hit);
}

void WorldBVH::All(const Ray& r, const RaycastSettings& settings, std::vector<RayCollision>& hits) const {
    WorldBVHDetail::ActiveQueryPath().all(Data(), r, settings, hits);
}

void WorldBVH::ClosestPacket(std::span<const Ray> rays, const RaycastSettings& settings, RayCollision* out,
                             uint8_t* hit) const {
    WorldBVHDetail::ActiveQueryPath().closestPacket(Data(), rays.data(), static_cast<int>(rays.size()), settings, out, hit);
}
