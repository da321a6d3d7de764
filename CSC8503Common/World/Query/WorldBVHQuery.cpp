#include "WorldBVH.h"

#include "QueryPathTable.h"
#include "RayQueryPath.h"

using namespace NCL::CSC8503;

WorldBVHDetail::QueryData WorldBVH::Data() const {
    const BatchInterleave mode = GetBatchInterleave();
    const bool big = mainTree.MemoryBytes() + mainSlots.size() * sizeof(SlotShape) > BatchInterleaveAutoBytes;
    return {&mainTree, mainSlots.data(), &deltaTree, deltaShapes.data(), always,
            mode == BatchInterleave::Always || (mode == BatchInterleave::Auto && big)};
}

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
