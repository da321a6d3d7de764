// Procedural meshes against the volumes they stand for: every vertex on the surface, normals
// outward and unit, triangles wound counter-clockwise seen from outside.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

#include "MeshGeneration.h"

using namespace NCL::Rendering;
using NCL::Maths::Vector3;

namespace MeshGenerationTests {
    // Checks winding: each face normal points the way of its vertices' normals.
    void ExpectOutwardWinding(const MeshData& m) {
        ASSERT_EQ(m.indices.size() % 3, 0u);
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            const Vector3& a = m.positions[m.indices[t]];
            const Vector3& b = m.positions[m.indices[t + 1]];
            const Vector3& c = m.positions[m.indices[t + 2]];
            const Vector3 face = Vector3::Cross(b - a, c - a);
            const Vector3 n = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
            EXPECT_GT(Vector3::Dot(face, n), 0.0f) << "triangle " << t / 3;
        }
    }
}

TEST(MeshGeneration, Cube_CornersAtHalfSizeOne) {
    const MeshData m = MeshGeneration::Cube();
    EXPECT_EQ(m.VertexCount(), 24u);
    EXPECT_EQ(m.TriangleCount(), 12u);
    for (const Vector3& p : m.positions) {
        EXPECT_FLOAT_EQ(std::fabs(p.x), 1.0f);
        EXPECT_FLOAT_EQ(std::fabs(p.y), 1.0f);
        EXPECT_FLOAT_EQ(std::fabs(p.z), 1.0f);
    }
    MeshGenerationTests::ExpectOutwardWinding(m);
}

TEST(MeshGeneration, Sphere_VerticesOnUnitSphere) {
    const MeshData m = MeshGeneration::Sphere(32, 24);
    for (size_t i = 0; i < m.VertexCount(); ++i) {
        EXPECT_NEAR(m.positions[i].Length(), 1.0f, 1e-5f);
        EXPECT_NEAR(m.normals[i].Length(), 1.0f, 1e-5f);
        EXPECT_NEAR(Vector3::Dot(m.positions[i], m.normals[i]), 1.0f, 1e-5f);
    }
    MeshGenerationTests::ExpectOutwardWinding(m);
}

TEST(MeshGeneration, Capsule_VerticesAtRadiusFromSegment) {
    // halfHeight 1.5, radius 0.75: segment from y = -0.75 to +0.75, tips at +-1.5.
    const MeshData m = MeshGeneration::Capsule(1.5f, 0.75f, 32, 12);
    float minY = 1e9f;
    float maxY = -1e9f;
    for (const Vector3& p : m.positions) {
        const float y = std::fmax(-0.75f, std::fmin(0.75f, p.y));
        EXPECT_NEAR((p - Vector3(0, y, 0)).Length(), 0.75f, 1e-5f);
        minY = std::fmin(minY, p.y);
        maxY = std::fmax(maxY, p.y);
    }
    EXPECT_NEAR(minY, -1.5f, 1e-6f);
    EXPECT_NEAR(maxY, 1.5f, 1e-6f);
    MeshGenerationTests::ExpectOutwardWinding(m);
}

TEST(MeshGeneration, Plane_FacesUp) {
    const MeshData m = MeshGeneration::Plane();
    EXPECT_EQ(m.TriangleCount(), 2u);
    MeshGenerationTests::ExpectOutwardWinding(m);
}

TEST(MeshGeneration, SlicesFor_FewestLevelsWithinTheBound) {
    // A circle of radius r pixels drawn as an inscribed n-gon: its edges lie r (1 - cos(pi / n))
    // inside. SlicesFor picks the first level within 0.25 px; the level before it is not.
    constexpr float Pi = 3.14159265358979323846f;
    auto sag = [&](float r, int n) { return r * (1.0f - std::cos(Pi / static_cast<float>(n))); };
    for (const float r : {0.1f, 1.0f, 3.0f, 5.0f, 10.0f, 30.0f, 60.0f, 100.0f, 116.0f}) {
        SCOPED_TRACE(r);
        const int n = MeshGeneration::SlicesFor(r, 0.25f);
        EXPECT_LE(sag(r, n), 0.25f);
        for (size_t i = 1; i < std::size(MeshGeneration::SliceLevels); ++i) {
            if (MeshGeneration::SliceLevels[i] == n) {
                EXPECT_GT(sag(r, MeshGeneration::SliceLevels[i - 1]), 0.25f);
            }
        }
    }
    // 3 px: 6 slices leave 3 (1 - cos 30 deg) = 0.40 px, 8 leave 0.23 px.
    EXPECT_EQ(MeshGeneration::SlicesFor(3.0f, 0.25f), 8);
    // Past 48 slices' reach (0.25 / (1 - cos 3.75 deg) = 116.7 px), and for no bound: the finest.
    EXPECT_EQ(MeshGeneration::SlicesFor(117.0f, 0.25f), MeshGeneration::DefaultSlices);
    EXPECT_EQ(MeshGeneration::SlicesFor(1e6f, 0.25f), MeshGeneration::DefaultSlices);
    EXPECT_EQ(MeshGeneration::SlicesFor(INFINITY, 0.25f), MeshGeneration::DefaultSlices);
    EXPECT_EQ(MeshGeneration::SlicesFor(1.0f, 0.0f), MeshGeneration::DefaultSlices);
    EXPECT_EQ(MeshGeneration::StacksFor(MeshGeneration::DefaultSlices), MeshGeneration::DefaultStacks);
}

TEST(MeshGeneration, SmallSphere_TensOfTriangles_CloseOne_AsBefore) {
    // A sphere 6 px across on screen (radius 3): 8 slices, 5 stacks, 8 * (2 * 5 - 2) = 64
    // triangles (the poles' rings are fans). 400 px across: the full 48 x 32, 48 * 62 = 2976.
    const int few = MeshGeneration::SlicesFor(3.0f, 0.25f);
    EXPECT_EQ(MeshGeneration::Sphere(few, MeshGeneration::StacksFor(few)).TriangleCount(), 64u);
    const int many = MeshGeneration::SlicesFor(200.0f, 0.25f);
    EXPECT_EQ(MeshGeneration::Sphere(many, MeshGeneration::StacksFor(many)).TriangleCount(),
              MeshGeneration::Sphere().TriangleCount());
    EXPECT_EQ(MeshGeneration::Sphere().TriangleCount(), 2976u);
}
