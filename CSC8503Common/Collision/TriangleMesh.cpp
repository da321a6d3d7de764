#include "TriangleMesh.h"

#include "RayPrimitives.h"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace NCL::CSC8503;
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

    // Each triangle's box, grown by 16 ulps of the mesh's magnitude so that no hit the triangle
    // test reports (rounded a few ulps) lies outside it; the same margin is given to every ray.
    const Vector3 extent = Vector3::Max(Vector3::Abs(out.boundsMin), Vector3::Abs(out.boundsMax));
    out.boxGrowth = 16.0f * std::numeric_limits<float>::epsilon() * std::max({extent.x, extent.y, extent.z}) + 1e-30f;
    std::vector<CSC8503::BVHBox> boxes(out.TriangleCount());
    for (size_t t = 0; t < boxes.size(); ++t) {
        const Vector3& a = out.vertices[out.indices[3 * t]];
        const Vector3& b = out.vertices[out.indices[3 * t + 1]];
        const Vector3& c = out.vertices[out.indices[3 * t + 2]];
        const Vector3 lo = Vector3::Min(a, Vector3::Min(b, c));
        const Vector3 hi = Vector3::Max(a, Vector3::Max(b, c));
        for (int k = 0; k < 3; ++k) {
            boxes[t].min[k] = lo[k] - out.boxGrowth;
            boxes[t].max[k] = hi[k] + out.boxGrowth;
        }
    }
    std::vector<std::uint32_t> slotTriangle;
    out.tree.Build(boxes, slotTriangle);

    // RayTriangleIntersection's per-triangle quantities, with its operations, in slot order.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    out.leaves.assign(out.tree.LeafCount(), TriangleMeshDetail::LeafTriangles{});
    for (size_t slot = 0; slot < slotTriangle.size(); ++slot) {
        TriangleMeshDetail::LeafTriangles& block = out.leaves[slot / 4];
        const size_t i = slot % 4;
        const std::uint32_t t = slotTriangle[slot];
        block.triangle[i] = t;
        Vector3 a, ab, ac, bc, n(nan, nan, nan);
        if (t != CSC8503::BVH8::NoPrimitive) {
            a = out.vertices[out.indices[3 * t]];
            const Vector3& b = out.vertices[out.indices[3 * t + 1]];
            const Vector3& c = out.vertices[out.indices[3 * t + 2]];
            ab = b - a;
            ac = c - a;
            bc = c - b;
            n = Vector3::Cross(ab, ac).Normalised();
            if (!(n.LengthSquared() > 0.5f)) {
                n = Vector3(nan, nan, nan);  // degenerate: no plane
            }
        }
        for (int k = 0; k < 3; ++k) {
            block.a[k][i] = a[k];
            block.n[k][i] = n[k];
            block.ab[k][i] = ab[k];
            block.ac[k][i] = ac[k];
            block.bc[k][i] = bc[k];
        }
    }
    return true;
}

namespace {
    const TriangleMeshDetail::MeshPathFunctions& ActiveMeshPath() {
#if NCL_RAY_QUERY_X86_PATHS
        switch (ActiveRayQueryPath()) {
            case RayQueryPath::AVX512: return TriangleMeshDetail::AVX512MeshPath;
            case RayQueryPath::AVX2: return TriangleMeshDetail::AVX2MeshPath;
            case RayQueryPath::Baseline: break;
        }
#endif
        return TriangleMeshDetail::BaselineMeshPath;
    }
}

bool TriangleMesh::RaycastLocal(const Ray& localRay, RayCollision& collision, bool cullBackFaces) const {
    if (!localRay.IsValid() || tree.IsEmpty() || !(collision.rayDistance >= 0.0f)) {
        return false;
    }
    const Vector3& o = localRay.GetPosition();
    const Vector3& d = localRay.GetDirection();
    const float origin[3] = {o.x, o.y, o.z};
    const float direction[3] = {d.x, d.y, d.z};
    const float margin = boxGrowth + 16.0f * std::numeric_limits<float>::epsilon() *
                                         std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(o.z)});
    const CSC8503::BVHRay ray = CSC8503::BVHRay::Make(origin, direction, margin);
    return ActiveMeshPath().raycast({&tree, leaves.data()}, localRay, ray, collision, cullBackFaces);
}

bool TriangleMesh::RaycastLocalExhaustive(const Ray& localRay, RayCollision& collision, bool cullBackFaces) const {
    // Closest hit in/out: each hit shrinks collision.rayDistance, so later triangles must be nearer.
    bool hit = false;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        hit |= CSC8503::CollisionDetection::RayTriangleIntersection(
            localRay, vertices[indices[i]], vertices[indices[i + 1]], vertices[indices[i + 2]], collision,
            cullBackFaces);
    }
    return hit;
}
