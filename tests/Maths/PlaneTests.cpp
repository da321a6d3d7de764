#include "MathsTestSupport.h"

#include "Plane.h"

namespace PlaneTests {
    using namespace NCL::Maths;
    using namespace MathsTestSupport;

    namespace PlaneTestsHelpers {
        // Three points in a 20 m cube that make a triangle with no angle below ~5 degrees at `a`.
        struct Tri {
            Vector3 a, b, c;
        };
        Tri RandomTriangle(std::mt19937& rng) {
            for (;;) {
                const Tri t{RandomVector(rng, -10.0f, 10.0f), RandomVector(rng, -10.0f, 10.0f),
                            RandomVector(rng, -10.0f, 10.0f)};
                const Vector3 ab = t.b - t.a;
                const Vector3 ac = t.c - t.a;
                if (ab.Length() > 0.5f && ac.Length() > 0.5f &&
                    Vector3::Cross(ab, ac).Length() > 0.1f * ab.Length() * ac.Length()) {
                    return t;
                }
            }
        }
    }

    TEST(Plane, Default_IsGroundPlaneFacingUp) {
        // y = 0 with normal +Y: (0, 2, 0) is 2 in front, (5, -1, 3) is 1 behind.
        const Plane p;
        EXPECT_TRUE(p.IsValid());
        EXPECT_EQ(p.GetNormal(), Vector3(0, 1, 0));
        EXPECT_EQ(p.GetDistance(), 0.0f);
        EXPECT_FLOAT_EQ(p.DistanceFromPlane(Vector3(0, 2, 0)), 2.0f);
        EXPECT_FLOAT_EQ(p.DistanceFromPlane(Vector3(5, -1, 3)), -1.0f);
    }

    TEST(Plane, Constructor_NormalisesNormalAndScalesDistance) {
        // (0, 0, 4) with d = -8 is the plane z = 2, stored as ((0, 0, 1), -2); (n, d) and (2n, 2d) agree.
        const Plane p(Vector3(0, 0, 4), -8.0f);
        EXPECT_EQ(p.GetNormal(), Vector3(0, 0, 1));
        EXPECT_FLOAT_EQ(p.GetDistance(), -2.0f);
        EXPECT_FLOAT_EQ(p.DistanceFromPlane(Vector3(7, -3, 2)), 0.0f);

        std::mt19937 rng(61);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 n = RandomVector(rng, -5.0f, 5.0f);
            if (n.Length() < 0.1f) {
                continue;
            }
            const float d = Uniform(rng, -20.0f, 20.0f);
            const Plane a(n, d);
            const Plane b(n * 2.0f, d * 2.0f);
            EXPECT_TRUE(a.IsValid()) << "sample " << i;
            EXPECT_TRUE(NearRel(a.GetNormal().Length(), 1.0f, 1e-6f)) << "sample " << i;
            EXPECT_TRUE(VectorNearRel(a.GetNormal(), b.GetNormal(), 1e-6f)) << "sample " << i;
            EXPECT_TRUE(NearRel(a.GetDistance(), b.GetDistance(), 1e-6f)) << "sample " << i;
            EXPECT_TRUE(NearRel(a.GetDistance(), d / n.Length(), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Plane, Constructor_ZeroNormalIsInvalid) {
        // No normal, no plane.
        EXPECT_FALSE(Plane(Vector3(0, 0, 0), 1.0f).IsValid());
    }

    TEST(Plane, AsVector4_IsNormalAndDistance) {
        // (A, B, C, D) of Ax + By + Cz + D = 0 with (A, B, C) unit: x = 3 is (1, 0, 0, -3).
        EXPECT_EQ(Plane(Vector3(2, 0, 0), -6.0f).AsVector4(), Vector4(1, 0, 0, -3));
    }

    TEST(Plane, PlaneFromTri_CounterClockwiseFacesViewer) {
        // The triangle (0,0,0), (1,0,0), (0,1,0) is counter-clockwise seen from +Z, so its normal is +Z;
        // listed clockwise it faces -Z.
        const Plane front = Plane::PlaneFromTri(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0));
        const Plane back = Plane::PlaneFromTri(Vector3(0, 0, 0), Vector3(0, 1, 0), Vector3(1, 0, 0));
        EXPECT_EQ(front.GetNormal(), Vector3(0, 0, 1));
        EXPECT_EQ(back.GetNormal(), Vector3(0, 0, -1));
        EXPECT_GT(front.DistanceFromPlane(Vector3(0.2f, 0.2f, 1.0f)), 0.0f);
    }

    TEST(Plane, PlaneFromTri_ContainsVerticesWithRightHandNormal) {
        // Random well-shaped triangles: each vertex lies on the plane (within 1e-5 of the 20 m scene),
        // the normal is unit and points along glm::cross(b - a, c - a).
        std::mt19937 rng(62);
        for (int i = 0; i < kSamples; ++i) {
            const PlaneTestsHelpers::Tri t = PlaneTestsHelpers::RandomTriangle(rng);
            const Plane p = Plane::PlaneFromTri(t.a, t.b, t.c);
            ASSERT_TRUE(p.IsValid()) << "sample " << i;
            EXPECT_TRUE(NearRel(p.GetNormal().Length(), 1.0f, 1e-6f)) << "sample " << i;
            const glm::vec3 expected = glm::normalize(glm::cross(ToGlm(t.b - t.a), ToGlm(t.c - t.a)));
            EXPECT_TRUE(VectorNearRel(p.GetNormal(), expected, 1e-5f)) << "sample " << i;
            for (const Vector3& v : {t.a, t.b, t.c}) {
                EXPECT_NEAR(p.DistanceFromPlane(v), 0.0f, 2e-5f * 20.0f) << "sample " << i;
            }
        }
    }

    TEST(Plane, PlaneFromTri_DegenerateIsInvalid) {
        // Three points on one line, two coincident points, or all three the same: no plane.
        EXPECT_FALSE(Plane::PlaneFromTri(Vector3(0, 0, 0), Vector3(1, 1, 1), Vector3(3, 3, 3)).IsValid());
        EXPECT_FALSE(Plane::PlaneFromTri(Vector3(1, 2, 3), Vector3(1, 2, 3), Vector3(4, 0, 1)).IsValid());
        EXPECT_FALSE(Plane::PlaneFromTri(Vector3(1, 2, 3), Vector3(1, 2, 3), Vector3(1, 2, 3)).IsValid());

        // Collinear points with non-representable coordinates, where rounding each point to floats
        // leaves a tiny cross product instead of an exact zero; c lies beyond b or behind a.
        std::mt19937 rng(63);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 a = RandomVector(rng, -10.0f, 10.0f);
            const Vector3 d = RandomUnitVector(rng) * Uniform(rng, 0.5f, 5.0f);
            const float k = (i % 2 == 0) ? Uniform(rng, 1.5f, 3.0f) : Uniform(rng, -3.0f, -0.5f);
            const Plane p = Plane::PlaneFromTri(a, a + d, a + d * k);
            EXPECT_FALSE(p.IsValid()) << "sample " << i;
        }
    }

    TEST(Plane, PlaneFromTri_ThinOrSmallTrianglesAreValid) {
        // A 10 m x 1 cm sliver 1 km from the origin and a 1 mm triangle at the origin still have planes
        // (both facing +Z): only rounding-level cross products count as collinear.
        const Plane sliver = Plane::PlaneFromTri(Vector3(1000, 0, 0), Vector3(1010, 0, 0), Vector3(1005, 0.01f, 0));
        ASSERT_TRUE(sliver.IsValid());
        EXPECT_TRUE(VectorNearRel(sliver.GetNormal(), Vector3(0, 0, 1), 1e-6f));
        const Plane small = Plane::PlaneFromTri(Vector3(0, 0, 0), Vector3(1e-3f, 0, 0), Vector3(0, 1e-3f, 0));
        ASSERT_TRUE(small.IsValid());
        EXPECT_TRUE(VectorNearRel(small.GetNormal(), Vector3(0, 0, 1), 1e-6f));
    }

    TEST(Plane, DistanceFromPlane_IsSignedEuclideanDistance) {
        // A point t along the normal from a point on the plane is at signed distance t, in front for
        // t > 0; 1e-5 of the ~40 m coordinates involved.
        std::mt19937 rng(64);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 n = RandomUnitVector(rng);
            const Vector3 onPlane = RandomVector(rng, -10.0f, 10.0f);
            const Plane p = Plane::PlaneFromPointNormal(onPlane, n * Uniform(rng, 0.1f, 10.0f));
            const float t = Uniform(rng, -20.0f, 20.0f);
            EXPECT_NEAR(p.DistanceFromPlane(onPlane), 0.0f, 1e-5f * 40.0f) << "sample " << i;
            EXPECT_NEAR(p.DistanceFromPlane(onPlane + n * t), t, 1e-5f * 40.0f) << "sample " << i;
            if (std::fabs(t) > 1e-3f) {
                EXPECT_EQ(p.PointInPlane(onPlane + n * t), t > 0.0f) << "sample " << i;
            }
        }
    }

    TEST(Plane, PointInPlane_HonoursTolerance) {
        // Against the plane y = 0: 0.05 behind is outside with no tolerance and inside with 0.1.
        const Plane p;
        EXPECT_TRUE(p.PointInPlane(Vector3(0, 1, 0)));
        EXPECT_TRUE(p.PointInPlane(Vector3(0, 0, 0)));
        EXPECT_FALSE(p.PointInPlane(Vector3(0, -0.05f, 0)));
        EXPECT_TRUE(p.PointInPlane(Vector3(0, -0.05f, 0), 0.1f));
    }
}  // namespace PlaneTests
