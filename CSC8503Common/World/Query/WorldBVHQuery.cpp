#include "WorldBVH.h"

#include "QueryPathTable.h"
#include "RayQueryPath.h"

using namespace NCL::CSC8503;

bool WorldBVH::InterleaveBatches() const {
    const BatchInterleave mode = GetBatchInterleave();
    return mode == BatchInterleave::Always || (mode == BatchInterleave::Auto && mainBytes > BatchInterleaveAutoBytes);
}

bool WorldBVH::Closest(const Ray& r, const RaycastSettings& settings, RayCollision& closest) const {
    return WorldBVHDetail::ActiveQueryPath().closest(queryData, r, settings, closest);
}

bool WorldBVH::ClosestCounted(const Ray& r, const RaycastSettings& settings, RayCollision& closest,
                              WorldBVHDetail::QueryCounters& counters) const {
    return WorldBVHDetail::ActiveQueryPath().closestCounted(queryData, r, settings, closest, counters);
}

bool WorldBVH::Any(const Ray& r, const RaycastSettings& settings, RayCollision& hit) const {
    return WorldBVHDetail::ActiveQueryPath().any(queryData, r, settings, hit);
}

void WorldBVH::All(const Ray& r, const RaycastSettings& settings, std::vector<RayCollision>& hits) const {
    WorldBVHDetail::ActiveQueryPath().all(queryData, r, settings, hits);
}

void WorldBVH::ClosestPacket(std::span<const Ray> rays, const RaycastSettings& settings, bool interleave,
                             RayCollision* out, uint8_t* hit) const {
    WorldBVHDetail::ActiveQueryPath().closestPacket(queryData, rays.data(), static_cast<int>(rays.size()), settings,
                                                    interleave, out, hit);
}

bool WorldBVH::ClosestTile(std::span<const Ray> rays, const RaycastSettings& settings, bool interleave,
                           RayCollision* out, uint8_t* hit) const {
    return WorldBVHDetail::ActiveQueryPath().closestTile(queryData, rays.data(), static_cast<int>(rays.size()), settings,
                                                  interleave, out, hit);
}

bool WorldBVH::ClosestTileCounted(std::span<const Ray> rays, const RaycastSettings& settings, RayCollision* out,
                                  uint8_t* hit, WorldBVHDetail::QueryCounters& counters) const {
    return WorldBVHDetail::ActiveQueryPath().closestTileCounted(queryData, rays.data(), static_cast<int>(rays.size()),
                                                                settings, out, hit, counters);
}
