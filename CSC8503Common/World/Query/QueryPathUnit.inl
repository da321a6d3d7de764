// One path of the world query as a translation unit: the translation unit CMake generates for
// each path (ncl_add_query_path, Query/CMakeLists.txt) defines these and includes this file:
//   NCL_QUERY_PATH_NAMESPACE  the path's namespace inside NCL::CSC8503 (WorldQueryAVX2)
//   NCL_QUERY_PATH_TABLE      its WorldBVHDetail::QueryPathFunctions (AVX2Path)
//   NCL_QUERY_PATH_LANES      4: BVHDetail::RayLanes (BVH.h); 8: Lanes8.inl
//   NCL_QUERY_PATH_TARGET     the instruction sets, as #pragma GCC target takes them; none for the
//                             baseline. A path with a target is compiled on x86 with GCC or Clang only.
//   NCL_LANES_MASK_REGISTERS  with 8 lanes: 1 compares into AVX-512 mask registers, 0 through MOVMSKPS
//
// Target region: every header is included before the region opens, so only the functions defined
// inside it (the traversal, the lanes, the queries) are compiled for the instruction set; the
// inline functions every file shares (std::, the collectors, the shape tests) keep their baseline
// code, and whichever copy the linker keeps runs on any CPU (tools/check_isa_regions.py checks it).
#include "QueryPathTable.h"

#include "CollisionVolume.h"
#include "GameObject.h"
#include "RayCollectors.h"
#include "RayPrimitives.h"
#include "WorldBounds.h"

#include <new>
#include <optional>
#include <type_traits>

#if NCL_QUERY_PATH_LANES == 8
#include <immintrin.h>
#endif

#if !defined(NCL_QUERY_PATH_TARGET) || NCL_RAY_QUERY_X86_PATHS

#define NCL_QUERY_PRAGMA_TEXT(text) _Pragma(#text)
#define NCL_QUERY_PRAGMA(text) NCL_QUERY_PRAGMA_TEXT(text)

#if defined(NCL_QUERY_PATH_TARGET)
#if defined(__clang__)
NCL_QUERY_PRAGMA(clang attribute push(__attribute__((target(NCL_QUERY_PATH_TARGET))), apply_to = function))
#else
#pragma GCC push_options
NCL_QUERY_PRAGMA(GCC target(NCL_QUERY_PATH_TARGET))
#endif
#endif

namespace NCL::CSC8503::NCL_QUERY_PATH_NAMESPACE {
#if NCL_QUERY_PATH_LANES == 8
#include "Lanes8.inl"
#else
    using Lanes = BVHDetail::RayLanes;
#endif
#include "BVHTraverse.inl"
#include "SingleRayQuery.inl"
#include "InterleavedQuery.inl"
#include "PacketQuery.inl"
#include "TileQuery.inl"
}

#if defined(NCL_QUERY_PATH_TARGET)
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

const NCL::CSC8503::WorldBVHDetail::QueryPathFunctions NCL::CSC8503::WorldBVHDetail::NCL_QUERY_PATH_TABLE{
    &NCL_QUERY_PATH_NAMESPACE::Closest, &NCL_QUERY_PATH_NAMESPACE::Any, &NCL_QUERY_PATH_NAMESPACE::All,
    &NCL_QUERY_PATH_NAMESPACE::ClosestPacket, &NCL_QUERY_PATH_NAMESPACE::ClosestTile,
    &NCL_QUERY_PATH_NAMESPACE::ClosestCounted, &NCL_QUERY_PATH_NAMESPACE::ClosestTileCounted};

#endif
