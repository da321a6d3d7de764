#pragma once
#include "BVH.h"
#include "Ray.h"
#include "TriangleMeshPaths.h"
#include "Vector3.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace NCL::CSC8503 {
    // An indexed triangle list in local space, counter-clockwise from the front; immutable, so
    // MeshVolumes share one.
    class TriangleMesh {
    public:
        // Checks the input (>= 1 triangle, indices in range, finite vertices); false with `error`
        // on failure ("index 12 of triangle 4 is 900, but there are 864 vertices").
        static bool Create(std::vector<Maths::Vector3> vertices, std::vector<std::uint32_t> indices,
                           TriangleMesh& out, std::string& error);

        std::span<const Maths::Vector3> Vertices() const { return vertices; }
        std::span<const std::uint32_t> Indices() const { return indices; }
        size_t TriangleCount() const { return indices.size() / 3; }
        // The local-space bounding box of every vertex.
        const Maths::Vector3& BoundsMin() const { return boundsMin; }
        const Maths::Vector3& BoundsMax() const { return boundsMax; }

        // Closest triangle hit of a ray in the mesh's LOCAL space (RayPrimitives.h contract; no
        // inside; normal faces the ray; of hits at the same distance, the triangle with the highest
        // index): Exhaustive tests every triangle with RayTriangleIntersection, RaycastLocal walks
        // the mesh's BVH on the instruction-set path ActiveRayQueryPath() names
        // (TriangleMeshPaths.h), with the same answer bit for bit.
        bool RaycastLocal(const Ray& localRay, RayCollision& collision, bool cullBackFaces) const;
        bool RaycastLocalExhaustive(const Ray& localRay, RayCollision& collision, bool cullBackFaces) const;

    private:
        std::vector<Maths::Vector3> vertices;
        std::vector<std::uint32_t> indices;
        CSC8503::BVH8 tree;                                     // over the triangles' boxes
        std::vector<TriangleMeshDetail::LeafTriangles> leaves;  // the triangles of each leaf block
        float boxGrowth = 0.0f;  // how much each box was grown (and each ray's margin)
        Maths::Vector3 boundsMin;
        Maths::Vector3 boundsMax;
    };
}
