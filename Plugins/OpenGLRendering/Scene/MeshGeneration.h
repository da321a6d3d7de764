#pragma once
// Meshes sized as the collision volumes they stand for, centred on the origin: counter-clockwise
// fronts, outward unit normals, UVs in [0, 1]; no GL. Curved surfaces are inscribed: vertices on
// the surface, faces inside it by at most r * (1 - cos(pi / slices)).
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
        // The slice counts a level of detail picks from (SlicesFor), coarsest first.
        constexpr int SliceLevels[] = {6, 8, 12, 16, 24, 32, DefaultSlices};

        // Level of detail: the fewest SliceLevels whose inscribed polygon keeps within
        // `maxDeviation` of a circle of radius `radius` (one unit for both, e.g. pixels): the
        // sagitta radius * (1 - cos(pi / slices)); DefaultSlices when none does, or for a radius
        // that is not finite.
        int SlicesFor(float radius, float maxDeviation);
        // Stacks, pole to pole, for `slices`: two thirds of them, at least 3 (DefaultStacks at
        // DefaultSlices); a capsule's cap has half as many.
        int StacksFor(int slices);

        // The cube from -1 to +1 (scale by half dimensions): 24 vertices, 12 triangles.
        MeshData Cube();
        // The sphere of radius 1: scaled by a sphere's radius it is that sphere.
        MeshData Sphere(int slices = DefaultSlices, int stacks = DefaultStacks);
        // A capsule as CapsuleVolume (along +Y, centre to tip `halfHeight`), one per size (it does
        // not scale uniformly); halfHeight < radius gives a sphere.
        MeshData Capsule(float halfHeight, float radius, int slices = DefaultSlices, int capStacks = DefaultStacks / 2);
        // The square y = 0, x and z from -1 to +1, facing +Y.
        MeshData Plane();
        // An indexed triangle list as drawn: area-weighted smooth normals, UVs all zero.
        MeshData FromTriangles(const std::vector<Maths::Vector3>& positions, const std::vector<std::uint32_t>& indices);
    }
}
