#include "TriangleMesh.h"

#include "CollisionDetection.h"

using namespace NCL;
using namespace NCL::Maths;

bool TriangleMesh::Create(std::vector<Vector3> vertices, std::vector<std::uint32_t> indices, TriangleMesh& out,
                          std::string& error) {
    if (indices.empty() || indices.size() % 3 != 0) {
        error = "a mesh needs a whole number of triangles (at least one); it has " +
                std::to_string(indices.size()) + " indices";
        return false;
    }
    for (size_t i = 0; i < vertices.size(); ++i) {
        if (!vertices[i].IsFinite()) {
            error = "vertex " + std::to_string(i) + " is not finite";
            return false;
        }
    }
    for (size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertices.size()) {
            error = "index " + std::to_string(i % 3) + " of triangle " + std::to_string(i / 3) + " is " +
                    std::to_string(indices[i]) + ", but there are " + std::to_string(vertices.size()) + " vertices";
            return false;
        }
    }
    out.boundsMin = out.boundsMax = vertices[indices[0]];
    for (const Vector3& v : vertices) {
        out.boundsMin = Vector3::Min(out.boundsMin, v);
        out.boundsMax = Vector3::Max(out.boundsMax, v);
    }
    out.vertices = std::move(vertices);
    out.indices = std::move(indices);
    return true;
}

bool TriangleMesh::RaycastLocal(const Ray& localRay, RayCollision& collision, bool cullBackFaces) const {
    // Closest hit in/out: each hit shrinks collision.rayDistance, so later triangles must be nearer.
    bool hit = false;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        hit |= CSC8503::CollisionDetection::RayTriangleIntersection(
            localRay, vertices[indices[i]], vertices[indices[i + 1]], vertices[indices[i + 2]], collision,
            cullBackFaces);
    }
    return hit;
}
