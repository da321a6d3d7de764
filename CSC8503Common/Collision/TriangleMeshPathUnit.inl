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
// only the functions defined inside (the traversal, the lanes, the triangle test) are compiled for
// the instruction set (tools/check_isa_regions.py checks it). The unit is compiled with
// -ffp-contract=off: the triangle test here must round as RayTriangleIntersection does.
#include "TriangleMeshPaths.h"

#include "RayTestSupport.h"
#include "Vector3.h"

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

    using Maths::Vector3;
    using TriangleMeshDetail::LeafTriangles;

    inline Vector3 Lane(const float (&v)[3][4], uint32_t i) { return {v[0][i], v[1][i], v[2][i]}; }

    // TriangleMeshDetail::MeshPathFunctions::raycast. Each slot is RayTriangleIntersection
    // (RayPrimitives.cpp) on the block's precomputed quantities, operation for operation, the
    // nearest hit kept in tmax and the hit recorded once at the end.
    bool Raycast(const TriangleMeshDetail::MeshQueryData& m, const Ray& r, const BVHRay& ray,
                 RayCollision& collision, bool cullBackFaces) {
        const Vector3& position = r.GetPosition();
        const Vector3& dir = r.GetDirection();
        float tmax = collision.rayDistance;
        uint32_t bestTriangle = BVH8::NoPrimitive;
        float bestDenom = 0.0f;
        Vector3 bestNormal;
        auto test = [&](uint32_t slot, float& t) {
            const LeafTriangles& block = m.leaves[slot >> 2];
            const uint32_t i = slot & 3u;
            const Vector3 n = Lane(block.n, i);
            const Vector3 origin = position - Lane(block.a, i);
            const float denom = Vector3::Dot(dir, n);
            if (denom == 0.0f || (cullBackFaces && denom > 0.0f)) {
                return false;
            }
            const float th = -Vector3::Dot(origin, n) / denom;
            // RayHitRecord::Wanted, and of hits at the same distance the highest triangle index,
            // the one the exhaustive loop records last.
            if (!(th >= 0.0f && th <= t) ||
                (th == t && bestTriangle != BVH8::NoPrimitive && block.triangle[i] < bestTriangle)) {
                return false;
            }
            const Vector3 ab = Lane(block.ab, i);
            const Vector3 ac = Lane(block.ac, i);
            const Vector3 p = origin + dir * th;
            if (Vector3::Dot(Vector3::Cross(n, ab), p) < 0.0f ||
                Vector3::Dot(Vector3::Cross(n, Lane(block.bc, i)), p - ab) < 0.0f ||
                Vector3::Dot(Vector3::Cross(n, -ac), p - ac) < 0.0f) {
                return false;
            }
            t = th;  // boxes beyond the nearest hit so far are skipped
            bestTriangle = block.triangle[i];
            bestDenom = denom;
            bestNormal = n;
            return false;
        };
        // A leaf block's triangles are loaded as soon as its box passes in the parent.
        auto pre = [&](uint32_t firstSlot, uint32_t) {
#if NCL_BVH_SSE2
            const char* p = reinterpret_cast<const char*>(m.leaves + (firstSlot >> 2));
            for (uint32_t line = 0; line < sizeof(LeafTriangles); line += 64) {
                _mm_prefetch(p + line, _MM_HINT_T0);
            }
#else
            (void)firstSlot;
#endif
        };
        (TraverseBVH8<Lanes, false>)(*m.tree, ray, tmax, test, pre, nullptr);
        if (bestTriangle == BVH8::NoPrimitive) {
            return false;
        }
        return RayHitRecord::Record(collision, tmax, r.PointAt(tmax), bestDenom < 0.0f ? bestNormal : -bestNormal);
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
