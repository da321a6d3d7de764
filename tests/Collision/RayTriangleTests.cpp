// Rays against triangles: RayTriangleIntersection.
//   c
//   | \        a = (0, 0, 0), b = (2, 0, 0), c = (0, 2, 0): counter-clockwise seen from +Z, so the
//   a--b       front normal is +Z; rays mostly come down -Z from z = 5
// Inside, edge and vertex hits (boundary included), outside misses, back-face culling,
// degenerate triangles, and random rays against a double-precision barycentric test.
#include "ShapeTestUtils.h"
#include "Sampler.h"

namespace RayTriangleTestsHelpers {
    using namespace ShapeTestUtils;

    // Coordinates below 16: 1e-5 is about ten float ULPs there.
    constexpr float kTol = 1e-5f;

    const Vector3 kA(0, 0, 0), kB(2, 0, 0), kC(0, 2, 0);

    bool CastDown(float x, float y, RayCollision& c, bool cull = false) {
        return CD::RayTriangleIntersection(Ray({x, y, 5}, {0, 0, -1}), kA, kB, kC, c, cull);
    }

    TEST(RayTriangle, Inside_Hits) {
        RayCollision c = Sentinel();
        ExpectHit(CastDown(0.5f, 0.5f, c), c, 5.0f, {0.5f, 0.5f, 0}, {0, 0, 1}, kTol, kTol);
        EXPECT_EQ(c.node, &sentinelTarget) << "triangle tests never write node";
    }

    // The boundary is part of the triangle: each edge's midpoint and each vertex.
    TEST(RayTriangle, EdgesAndVertices_Hit) {
        const Vector3 points[] = {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
        for (const Vector3& p : points) {
            SCOPED_TRACE(Str(p));
            RayCollision c = Sentinel();
            ExpectHit(CastDown(p.x, p.y, c), c, 5.0f, p, {0, 0, 1}, kTol, kTol);
        }
    }

    TEST(RayTriangle, Outside_Misses) {
        const Vector3 points[] = {{1, -1e-4f, 0}, {-1e-4f, 1, 0},  {1.0001f, 1.0001f, 0}, {3, 3, 0},
                                  {-1, -1, 0},    {2.0001f, 0, 0}, {0, 2.0001f, 0}};
        for (const Vector3& p : points) {
            SCOPED_TRACE(Str(p));
            RayCollision c = Sentinel();
            EXPECT_FALSE(CastDown(p.x, p.y, c));
            EXPECT_TRUE(Untouched(c));
        }
    }

    // Two-sided by default: from behind it hits with the normal facing the ray (-Z).
    TEST(RayTriangle, FromBehind_HitsByDefault_NormalFacesRay) {
        RayCollision c = Sentinel();
        ExpectHit(CD::RayTriangleIntersection(Ray({0.5f, 0.5f, -3}, {0, 0, 1}), kA, kB, kC, c), c, 3.0f,
                  {0.5f, 0.5f, 0}, {0, 0, -1}, kTol, kTol);
    }

    TEST(RayTriangle, CullBackFaces_FromBehindMisses_FromFrontHits) {
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({0.5f, 0.5f, -3}, {0, 0, 1}), kA, kB, kC, c, true));
        EXPECT_TRUE(Untouched(c));
        ExpectHit(CastDown(0.5f, 0.5f, c, true), c, 5.0f, {0.5f, 0.5f, 0}, {0, 0, 1}, kTol, kTol);
        // Winding decides the front: the same triangle listed clockwise is culled from +Z.
        c = Sentinel();
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({0.5f, 0.5f, 5}, {0, 0, -1}), kA, kC, kB, c, true));
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayTriangle, DegenerateTriangles_Miss) {
        RayCollision c = Sentinel();
        // Collinear along x, through the ray's path.
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({1, 0, 5}, {0, 0, -1}), {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, c));
        // Two vertices the same.
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({0, 0, 5}, {0, 0, -1}), {0, 0, 0}, {0, 0, 0}, {2, 0, 0}, c));
        // All three the same, on the ray.
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({1, 1, 5}, {0, 0, -1}), {1, 1, 0}, {1, 1, 0}, {1, 1, 0}, c));
        // Collinear and hit edge-on by a ray in their line.
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({-1, 0, 0}, {1, 0, 0}), {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, c));
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayTriangle, ParallelOrBehind_Misses) {
        RayCollision c = Sentinel();
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({-1, 0.5f, 0}, {1, 0, 0}), kA, kB, kC, c));    // in its plane
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({0.5f, 0.5f, 1}, {1, 0, 0}), kA, kB, kC, c));  // above, parallel
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray({0.5f, 0.5f, 5}, {0, 0, 1}), kA, kB, kC, c));  // behind
        EXPECT_TRUE(Untouched(c));
    }

    // The same triangle far from the origin: edge tests relative to a vertex keep the answer to the
    // precision of the coordinates (a float ULP at 1e4 is ~9.8e-4; 4e-3 allows four).
    TEST(RayTriangle, FarFromOrigin_InsideHitsOutsideMisses) {
        const Vector3 offset(1e4f, -1e4f, 1e4f);
        RayCollision c = Sentinel();
        ExpectHit(CD::RayTriangleIntersection(Ray(offset + Vector3(0.5f, 0.5f, 5), {0, 0, -1}), offset + kA,
                                              offset + kB, offset + kC, c),
                  c, 5.0f, offset + Vector3(0.5f, 0.5f, 0), {0, 0, 1}, 4e-3f, 1e-5f);
        c = Sentinel();
        EXPECT_FALSE(CD::RayTriangleIntersection(Ray(offset + Vector3(1.1f, 1.1f, 5), {0, 0, -1}), offset + kA,
                                                 offset + kB, offset + kC, c));
        EXPECT_TRUE(Untouched(c));
    }

    TEST(RayTriangleClosestHit, LimitJustShortMisses_ExactlyAtLimitHits) {
        const float justShort = std::nextafter(5.0f, 0.0f);
        RayCollision c = Sentinel(justShort);
        EXPECT_FALSE(CastDown(0.5f, 0.5f, c));
        EXPECT_TRUE(Untouched(c, justShort));
        c = Sentinel(5.0f);
        ExpectHit(CastDown(0.5f, 0.5f, c), c, 5.0f, {0.5f, 0.5f, 0}, {0, 0, 1}, 0.0f, 0.0f);
    }

    // Random triangles and rays aimed near them, against Moller-Trumbore in double. Left out: rays
    // whose barycentric coordinates are within 1e-5 of an edge, where float and double may honestly
    // disagree, and rays within ~0.5 degree of the plane.
    TEST(RayTriangle, RandomRays_AgreeWithDoubleBarycentric) {
        std::mt19937 rng(8101);
        NCL::Maths::FloatDistribution pos(-5.0f, 5.0f), bary(-0.3f, 1.3f);
        int hits = 0, misses = 0, skipped = 0;
        for (int i = 0; i < 4000; ++i) {
            const Vector3 a(pos(rng), pos(rng), pos(rng)), b(pos(rng), pos(rng), pos(rng)),
                c3(pos(rng), pos(rng), pos(rng));
            const D3 e1 = D3(b) - D3(a), e2 = D3(c3) - D3(a);
            const D3 nrm = Cross(e1, e2);
            if (Length(nrm) < 0.5) {
                ++skipped;
                continue;
            }
            const float u = bary(rng), v = bary(rng);
            const Vector3 target = a + (b - a) * u + (c3 - a) * v;
            const Vector3 origin = target + RandomUnitVector(rng) * 8.0f;
            const Ray ray(origin, target - origin);
            const D3 d = Normalised(D3(ray.GetDirection())), o(origin);
            // Moller-Trumbore.
            const D3 pvec = Cross(d, e2);
            const double det = Dot(e1, pvec);
            const D3 tvec = o - D3(a);
            const double bu = Dot(tvec, pvec) / det;
            const D3 qvec = Cross(tvec, e1);
            const double bv = Dot(d, qvec) / det;
            const double t = Dot(e2, qvec) / det;
            const double cosine = std::fabs(Dot(Normalised(nrm), d));
            const double margin = std::min({bu, bv, 1.0 - bu - bv});
            if (std::fabs(margin) < 1e-5 || cosine < 0.01) {
                ++skipped;
                continue;
            }
            const bool refHit = margin > 0 && t >= 0;
            RayCollision c = Sentinel();
            const bool hit = CD::RayTriangleIntersection(ray, a, b, c3, c);
            ASSERT_EQ(hit, refHit) << i << " margin " << margin << " t " << t;
            if (!hit) {
                EXPECT_TRUE(Untouched(c)) << i;
                ++misses;
                continue;
            }
            ++hits;
            EXPECT_NEAR(c.rayDistance, t, 1e-4 / cosine) << i;  // 1e-4 off the plane, seen along the ray
            EXPECT_NEAR(Dot(Normalised(nrm), D3(c.collidedAt) - D3(a)), 0.0, 1e-4) << i;
            EXPECT_NEAR(c.normal.Length(), 1.0f, 1e-5f) << i;
            EXPECT_LT(Vector3::Dot(c.normal, ray.GetDirection()), 0.0f) << i;
            EXPECT_NEAR(std::fabs(Dot(D3(c.normal), Normalised(nrm))), 1.0, 1e-5) << i;
        }
        EXPECT_GT(hits, 600);  // about a fifth of the aim points lie inside
        EXPECT_GT(misses, 2000);
        EXPECT_LT(skipped, 400);
    }
}  // namespace RayTriangleTestsHelpers
