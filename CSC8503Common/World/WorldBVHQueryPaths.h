#pragma once
// The per-instruction-set query functions behind WorldBVH::Closest, Any and All (RayQueryPath.h
// says how one is chosen). Each is WorldBVHQuery.inl compiled in a namespace of its own: the
// baseline in WorldBVHQuery.cpp, the others in WorldBVHQueryAVX2.cpp and WorldBVHQueryAVX512.cpp.
//
// Target regions: an instruction-set file includes every header first and only then opens its
// target region (#pragma GCC target, or clang's attribute pragma) and includes the traversal.
// Only functions defined inside the region are compiled for the instruction set; the inline
// functions all files share (std::, the collectors, the shape tests) were defined before it and
// keep their baseline code, so whichever copy the linker keeps runs on any CPU.
#include "RayQueryPath.h"
#include "WorldBVH.h"

#include <cstdint>
#include <new>
#include <optional>
#include <type_traits>
#include <vector>

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define NCL_RAY_QUERY_X86_PATHS 1
#else
#define NCL_RAY_QUERY_X86_PATHS 0
#endif

namespace NCL::CSC8503::WorldBVHDetail {
    struct QueryPathFunctions {
        bool (*closest)(const QueryData&, const Ray&, const RaycastSettings&, RayCollision&);
        bool (*any)(const QueryData&, const Ray&, const RaycastSettings&, RayCollision&);
        void (*all)(const QueryData&, const Ray&, const RaycastSettings&, std::vector<RayCollision>&);
        // Closest for rays[0..count), count <= 16 (WorldBVHPacket.inl).
        void (*closestPacket)(const QueryData&, const Ray*, int, const RaycastSettings&, RayCollision*, uint8_t*);
    };
    extern const QueryPathFunctions BaselinePath;
#if NCL_RAY_QUERY_X86_PATHS
    extern const QueryPathFunctions AVX2Path;
    extern const QueryPathFunctions AVX512Path;
#endif
    // The functions of ActiveRayQueryPath().
    const QueryPathFunctions& ActiveQueryPath();
}
