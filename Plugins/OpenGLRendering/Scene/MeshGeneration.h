#pragma once
// Procedural meshes sized exactly as the collision volumes they stand for (CSC8503Common), so that
// what is drawn is what a ray hits. All are centred on the origin, counter-clockwise front faces,
// outward unit normals and UVs in [0, 1]. No GL here: OGLMesh uploads the result.
//
// Curved surfaces are inscribed polygons: every vertex lies on the true surface and the flat
// faces in between lie inside it, by at most r * (1 - cos(pi / slices)) (0.2% of r for 48 slices).
#include <cstdint>
#include <vector>

#include "Vector2.h"
#include "Vector3.h"

namespace NCL::Rendering {
    struct MeshData {
        std::vector<Maths::Vector3> positions;
        std::vector<Maths::Vector3> normals;
        std::vector<Maths::Vector2> uvs;
        std::vector<std::uint32_t> indices;  // triangles

        size_t VertexCount() const { return positions.size(); }
        size_t TriangleCount() const { return indices.size() / 3; }
    };

    namespace MeshGeneration {
        constexpr int DefaultSlices = 48;  // around the axis
        constexpr int DefaultStacks = 32;  // pole to pole (sphere) / per cap (capsule: half of it)

        // The cube from -1 to +1 on each axis (half size 1): scaled by an AABB's or OBB's half
        // dimensions it is that box. 24 vertices (flat faces), 12 triangles.
        MeshData Cube();
        // The sphere of radius 1: scaled by a sphere's radius it is that sphere.
        MeshData Sphere(int slices = DefaultSlices, int stacks = DefaultStacks);
        // A capsule along +Y, `halfHeight` from centre to tip (caps included) and `radius`, as
        // CapsuleVolume: hemispheres of `radius` centred at y = +-(halfHeight - radius) joined by a
        // cylinder. Capsules do not scale uniformly, so build one per size instead of scaling.
        // halfHeight < radius is treated as halfHeight == radius (a sphere).
        MeshData Capsule(float halfHeight, float radius, int slices = DefaultSlices, int capStacks = DefaultStacks / 2);
        // The square y = 0, x and z from -1 to +1, facing +Y.
        MeshData Plane();
        // An indexed triangle list as drawn: the same positions and triangles, smooth normals
        // (each vertex the area-weighted sum of its triangles' normals), UVs all zero.
        MeshData FromTriangles(const std::vector<Maths::Vector3>& positions, const std::vector<std::uint32_t>& indices);
    }
}
