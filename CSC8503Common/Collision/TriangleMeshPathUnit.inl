// One path of the triangle-mesh query as a translation unit: the translation unit CMake generates
// for each path (ncl_add_mesh_path, Collision/CMakeLists.txt) defines these and includes this file:
//   NCL_MESH_PATH_NAMESPACE   the path's namespace inside NCL::CSC8503 (MeshQueryAVX2)
//   NCL_MESH_PATH_TABLE       its TriangleMeshDetail::MeshPathFunctions (AVX2MeshPath)
//   NCL_MESH_PATH_LANES       4: BVHDetail::RayLanes (BVH.h); 8: Lanes8.inl
//   NCL_MESH_PATH_TARGET      the instruction sets, as #pragma GCC target takes them; none for the
//                             baseline. A path with a target is compiled on x86 with GCC or Clang only.
//   NCL_LANES_MASK_REGISTERS  with 8 lanes: 1 compares into AVX-512 mask registers, 0 through MOVMSKPS
//
// Target region as World/Query/QueryPathUnit.inl's: every header is included before it opens, so
// only the functions defined inside (the traversal, the lanes) are compiled for the instruction set
// (tools/check_isa_regions.py checks it); the triangle test is RayPrimitives.cpp's, called.
#include "TriangleMeshPaths.h"

#include "RayPrimitives.h"

#include <cstdint>

#if NCL_MESH_PATH_LANES == 8
#include <immintrin.h>
#endif

#if !defined(NCL_MESH_PATH_TARGET) || NCL_RAY_QUERY_X86_PATHS

#define NCL_MESH_PRAGMA_TEXT(text) _Pragma(#text)
#define NCL_MESH_PRAGMA(text) NCL_MESH_PRAGMA_TEXT(text)

#if defined(NCL_MESH_PATH_TARGET)
#if defined(__clang__)
NCL_MESH_PRAGMA(clang attribute push(__attribute__((target(NCL_MESH_PATH_TARGET))), apply_to = function))
#else
#pragma GCC push_options
NCL_MESH_PRAGMA(GCC target(NCL_MESH_PATH_TARGET))
#endif
#endif

namespace NCL::CSC8503::NCL_MESH_PATH_NAMESPACE {
#if NCL_MESH_PATH_LANES == 8
#include "Lanes8.inl"
#else
    using Lanes = BVHDetail::RayLanes;
#endif
#include "BVHTraverse.inl"

    // TriangleMeshDetail::MeshPathFunctions::raycast.
    bool Raycast(const TriangleMeshDetail::MeshQueryData& m, const Ray& r, const BVHRay& ray,
                 RayCollision& collision, bool cullBackFaces) {
        bool hit = false;
        float tmax = collision.rayDistance;
        auto test = [&](uint32_t slot, float& t) {
            const uint32_t tri = m.slotTriangle[slot];
            if (tri != BVH8::NoPrimitive &&
                CollisionDetection::RayTriangleIntersection(r, m.vertices[m.indices[3 * tri]],
                                                            m.vertices[m.indices[3 * tri + 1]],
                                                            m.vertices[m.indices[3 * tri + 2]], collision,
                                                            cullBackFaces)) {
                hit = true;
                t = collision.rayDistance;  // boxes beyond the nearest hit so far are skipped
            }
            return false;
        };
        (TraverseBVH8<Lanes, false>)(*m.tree, ray, tmax, test, [](uint32_t, uint32_t) {}, nullptr);
        return hit;
    }
}

#if defined(NCL_MESH_PATH_TARGET)
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

const NCL::CSC8503::TriangleMeshDetail::MeshPathFunctions NCL::CSC8503::TriangleMeshDetail::NCL_MESH_PATH_TABLE{
    &NCL_MESH_PATH_NAMESPACE::Raycast};

#endif
