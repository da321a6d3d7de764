// The AVX2 query path (RayQueryPath.h): one 8-lane slab test per node
// (WorldBVHQueryLanes8.inl). Every header comes before the target region (WorldBVHQueryPaths.h
// says why).
#include "WorldBVHQueryPaths.h"

#if NCL_RAY_QUERY_X86_PATHS
#include "CollisionVolume.h"
#include "GameObject.h"
#include "RayCollectors.h"
#include "RayPrimitives.h"
#include "WorldBounds.h"

#include <immintrin.h>

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif

namespace NCL::CSC8503::WorldQueryAVX2 {
#define NCL_LANES_MASK_REGISTERS 0
#include "WorldBVHQueryLanes8.inl"
#include "BVHTraverse.inl"
#include "WorldBVHQuery.inl"
#include "WorldBVHInterleave.inl"
#include "WorldBVHPacket.inl"
}

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

const NCL::CSC8503::WorldBVHDetail::QueryPathFunctions NCL::CSC8503::WorldBVHDetail::AVX2Path{
    &WorldQueryAVX2::Closest, &WorldQueryAVX2::Any, &WorldQueryAVX2::All, &WorldQueryAVX2::ClosestPacket};
#endif
