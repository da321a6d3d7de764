#pragma once
// The triangle-mesh query (TriangleMesh::RaycastLocal) compiled once per instruction-set path,
// as the world query is (RayQueryPathChoice.h chooses the path for both): each path is
// TriangleMeshPathUnit.inl compiled in a namespace of its own, in a translation unit that CMake
// generates (ncl_add_mesh_path, Collision/CMakeLists.txt).
#include "BVH.h"
#include "Ray.h"
#include "RayQueryPathChoice.h"
#include "Vector3.h"

#include <cstdint>

namespace NCL::CSC8503::TriangleMeshDetail {
    // What a path's query reads.
    struct MeshQueryData {
        const BVH8* tree;
        const uint32_t* slotTriangle;  // the triangle of each tree slot, or BVH8::NoPrimitive
        const Maths::Vector3* vertices;
        const uint32_t* indices;
    };

    // One path's query.
    struct MeshPathFunctions {
        // The closest hit of `r` (valid) within collision.rayDistance (>= 0), `ray` prepared from
        // it with the mesh's margin: TriangleMesh::RaycastLocal's contract, and the answer of
        // RaycastLocalExhaustive bit for bit in distance.
        bool (*raycast)(const MeshQueryData&, const Ray& r, const BVHRay& ray, RayCollision&, bool cullBackFaces);
    };
    extern const MeshPathFunctions BaselineMeshPath;
#if NCL_RAY_QUERY_X86_PATHS
    extern const MeshPathFunctions AVX2MeshPath;
    extern const MeshPathFunctions AVX512MeshPath;
#endif
}
