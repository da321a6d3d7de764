#pragma once
// The triangle-mesh query (TriangleMesh::RaycastLocal) compiled once per instruction-set path,
// as the world query is (RayQueryPathChoice.h chooses the path for both): each path is
// TriangleMeshPathUnit.inl compiled in a namespace of its own, in a translation unit that CMake
// generates (ncl_add_mesh_path, Collision/CMakeLists.txt).
#include "BVH.h"
#include "Ray.h"
#include "RayQueryPathChoice.h"

#include <cstdint>

namespace NCL::CSC8503::TriangleMeshDetail {
    // The triangles of one leaf block of the mesh's tree, slot i of the block in lane i: what
    // CollisionDetection::RayTriangleIntersection derives from the vertices alone, computed with
    // its operations (so a query on these gives its bits): a, ab = b - a, ac = c - a,
    // bc = c - b and n = Cross(ab, ac).Normalised(), each [x, y, z][lane]. A degenerate triangle
    // (the function's own test) and a padding slot have a NaN normal, which no ray hits.
    struct alignas(64) LeafTriangles {
        float a[3][4];
        float n[3][4];
        float ab[3][4];
        float ac[3][4];
        float bc[3][4];
        uint32_t triangle[4];  // the triangle's index in the mesh, BVH8::NoPrimitive for padding
    };
    static_assert(sizeof(LeafTriangles) == 256, "four cache lines per leaf block");

    // What a path's query reads.
    struct MeshQueryData {
        const BVH8* tree;
        const LeafTriangles* leaves;  // leaf block i of the tree
    };

    // One path's query.
    struct MeshPathFunctions {
        // The closest hit of `r` (valid) within collision.rayDistance (>= 0), `ray` prepared from
        // it with the mesh's margin: TriangleMesh::RaycastLocal's contract, and the answer of
        // RaycastLocalExhaustive bit for bit (among hits at the same distance, the triangle with
        // the highest index).
        bool (*raycast)(const MeshQueryData&, const Ray& r, const BVHRay& ray, RayCollision&, bool cullBackFaces);
    };
    extern const MeshPathFunctions BaselineMeshPath;
#if NCL_RAY_QUERY_X86_PATHS
    extern const MeshPathFunctions AVX2MeshPath;
    extern const MeshPathFunctions AVX512MeshPath;
#endif
}
