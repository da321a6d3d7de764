#pragma once
// The functions of one instruction-set path of the world query (RayQueryPath.h chooses one), and
// the paths this build holds. Each path is QueryPathUnit.inl compiled in a namespace of its own,
// in a translation unit that CMake generates (ncl_add_query_path, Query/CMakeLists.txt).
#include "RayQueryPathChoice.h"
#include "WorldBVH.h"

#include <cstdint>
#include <vector>

namespace NCL::CSC8503::WorldBVHDetail {
    // WorldBVH's queries on one path, on the data of an up-to-date structure.
    struct QueryPathFunctions {
        bool (*closest)(const QueryData&, const Ray&, const RaycastSettings&, RayCollision&);
        bool (*any)(const QueryData&, const Ray&, const RaycastSettings&, RayCollision&);
        void (*all)(const QueryData&, const Ray&, const RaycastSettings&, std::vector<RayCollision>&);
        // Closest for rays[0..count), count <= WorldBVH::PacketRays; `interleave` as
        // WorldBVH::ClosestPacket's.
        void (*closestPacket)(const QueryData&, const Ray*, int, const RaycastSettings&, bool interleave,
                              RayCollision*, uint8_t*);
        // Closest for rays[0..count), count <= WorldBVH::TileRays (WorldBVH::ClosestTile).
        bool (*closestTile)(const QueryData&, const Ray*, int, const RaycastSettings&, bool interleave,
                            RayCollision*, uint8_t*);
        // closest, adding what it did to the counters (WorldBVH::ClosestCounted).
        bool (*closestCounted)(const QueryData&, const Ray&, const RaycastSettings&, RayCollision&, QueryCounters&);
        // closestTile, adding what it did to the counters (WorldBVH::ClosestTileCounted).
        bool (*closestTileCounted)(const QueryData&, const Ray*, int, const RaycastSettings&, RayCollision*, uint8_t*,
                                   QueryCounters&);
    };
    extern const QueryPathFunctions BaselinePath;
#if NCL_RAY_QUERY_X86_PATHS
    extern const QueryPathFunctions AVX2Path;
    extern const QueryPathFunctions AVX512Path;
#endif
    // The functions of ActiveRayQueryPath() (RayQueryPath.h).
    const QueryPathFunctions& ActiveQueryPath();
}
