#pragma once
#include "BVH.h"
#include "Vector3.h"
#include "Ray.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace NCL::CSC8503 {
    // An indexed triangle list in an object's local space: the shape of a MeshVolume. Immutable
    // once made, so one mesh can be shared by many objects (MeshVolume holds a shared_ptr).
    // Triangles are counter-clockwise seen from their front.
    class TriangleMesh {
    public:
        // Checks the input (at least one triangle, indices a multiple of 3 and in range, vertices
        // finite). On failure returns false with `error` saying what is wrong, e.g.
        // "index 12 of triangle 4 is 900, but there are 864 vertices".
        static bool Create(std::vector<Maths::Vector3> vertices, std::vector<std::uint32_t> indices,
                           TriangleMesh& out, std::string& error);

        std::span<const Maths::Vector3> Vertices() const { return vertices; }
        std::span<const std::uint32_t> Indices() const { return indices; }
        size_t TriangleCount() const { return indices.size() / 3; }
        // The local-space bounding box of every vertex.
        const Maths::Vector3& BoundsMin() const { return boundsMin; }
        const Maths::Vector3& BoundsMax() const { return boundsMax; }

        // The closest triangle hit of a ray given in THIS MESH'S local space, by the contract of
        // CollisionDetection.h (0 <= t <= collision.rayDistance; untouched on a miss; the normal
        // faces the ray). A mesh is a surface, not a solid: there is no inside. With
        // cullBackFaces, triangles seen from behind are not hit. Goes through the mesh's own BVH
        // (built by Create); RaycastLocalExhaustive tests every triangle, as the reference.
        bool RaycastLocal(const Ray& localRay, RayCollision& collision, bool cullBackFaces) const;
        bool RaycastLocalExhaustive(const Ray& localRay, RayCollision& collision, bool cullBackFaces) const;

    private:
        std::vector<Maths::Vector3> vertices;
        std::vector<std::uint32_t> indices;
        CSC8503::BVH8 tree;                      // over the triangles' boxes
        std::vector<std::uint32_t> slotTriangle;  // triangle of each tree slot, or NoPrimitive
        float boxGrowth = 0.0f;                   // how much each box was grown (and each ray's margin)
        Maths::Vector3 boundsMin;
        Maths::Vector3 boundsMax;
    };
}
