#include "MathsTestSupport.h"

#include "Maths.h"
#include "Vector2.h"
#include "Vector3.h"
#include "Vector4.h"

namespace VectorTests {
    using namespace NCL::Maths;
    using namespace MathsTestSupport;

    TEST(Vector3, DotAndCross_MatchGlm) {
        // Random vectors in a 200 m cube against glm::dot and glm::cross: the dot within 1e-6 of its
        // largest possible size (3 * 100^2), the cross within 1e-6 of its own size.
        std::mt19937 rng(1);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 a = RandomVector(rng, -100.0f, 100.0f);
            const Vector3 b = RandomVector(rng, -100.0f, 100.0f);
            EXPECT_NEAR(Vector3::Dot(a, b), glm::dot(ToGlm(a), ToGlm(b)), 1e-6f * 3e4f) << "sample " << i;
            EXPECT_TRUE(VectorNearRel(Vector3::Cross(a, b), glm::cross(ToGlm(a), ToGlm(b)), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Vector3, Cross_IsRightHanded) {
        // X x Y = Z, Y x Z = X, Z x X = Y.
        EXPECT_EQ(Vector3::Cross(Vector3(1, 0, 0), Vector3(0, 1, 0)), Vector3(0, 0, 1));
        EXPECT_EQ(Vector3::Cross(Vector3(0, 1, 0), Vector3(0, 0, 1)), Vector3(1, 0, 0));
        EXPECT_EQ(Vector3::Cross(Vector3(0, 0, 1), Vector3(1, 0, 0)), Vector3(0, 1, 0));
    }

    TEST(Vector3, Normalised_MatchesGlmAndLeavesZeroUnchanged) {
        // Unit length along the same direction as glm::normalize; (0, 0, 0) has no direction and is
        // returned as it is.
        std::mt19937 rng(2);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 v = RandomVector(rng, -100.0f, 100.0f);
            EXPECT_TRUE(VectorNearRel(v.Normalised(), glm::normalize(ToGlm(v)), 1e-6f)) << "sample " << i;
        }
        EXPECT_EQ(Vector3(0, 0, 0).Normalised(), Vector3(0, 0, 0));
        Vector3 w(0, 3, 4);
        w.Normalise();
        EXPECT_TRUE(VectorNearRel(w, Vector3(0, 0.6f, 0.8f), 1e-7f));
    }

    TEST(Vector3, MinMaxElements_AreSignedValues) {
        // (-5, 2, 3): largest by value is 3 (not -5 by magnitude), smallest is -5.
        const Vector3 v(-5, 2, 3);
        EXPECT_EQ(v.GetMaxElement(), 3.0f);
        EXPECT_EQ(v.GetMinElement(), -5.0f);
        EXPECT_EQ(Vector3::Min(Vector3(1, 5, -2), Vector3(3, -1, 0)), Vector3(1, -1, -2));
        EXPECT_EQ(Vector3::Max(Vector3(1, 5, -2), Vector3(3, -1, 0)), Vector3(3, 5, 0));
        EXPECT_EQ(Vector3::Abs(Vector3(-1, 2, -3)), Vector3(1, 2, 3));
    }

    TEST(Vector3, Arithmetic_IsComponentWise) {
        // +, -, scalar and component-wise * and /, and indexing by component.
        const Vector3 a(1, 2, 3);
        const Vector3 b(4, 5, 6);
        EXPECT_EQ(a + b, Vector3(5, 7, 9));
        EXPECT_EQ(b - a, Vector3(3, 3, 3));
        EXPECT_EQ(-a, Vector3(-1, -2, -3));
        EXPECT_EQ(a * 2.0f, Vector3(2, 4, 6));
        EXPECT_EQ(2.0f * a, Vector3(2, 4, 6));
        EXPECT_EQ(b / 2.0f, Vector3(2, 2.5f, 3));
        EXPECT_EQ(a * b, Vector3(4, 10, 18));
        EXPECT_EQ(b / a, Vector3(4, 2.5f, 2));
        EXPECT_EQ(a[0], 1.0f);
        EXPECT_EQ(a[2], 3.0f);
        EXPECT_TRUE(a.IsFinite());
        EXPECT_FALSE(Vector3(0, INFINITY, 0).IsFinite());
        EXPECT_FALSE(Vector3(std::nanf(""), 0, 0).IsFinite());
    }

    TEST(Vector4, DotAndLength_MatchGlm) {
        // Homogeneous vectors against glm::dot (within 1e-6 of its largest size, 4 * 10^2) and
        // glm::length (relative 1e-6).
        std::mt19937 rng(3);
        for (int i = 0; i < kSamples; ++i) {
            const Vector4 a(RandomVector(rng, -10.0f, 10.0f), Uniform(rng, -10.0f, 10.0f));
            const Vector4 b(RandomVector(rng, -10.0f, 10.0f), Uniform(rng, -10.0f, 10.0f));
            EXPECT_NEAR(Vector4::Dot(a, b), glm::dot(ToGlm(a), ToGlm(b)), 1e-6f * 400.0f) << "sample " << i;
            EXPECT_TRUE(NearRel(a.Length(), glm::length(ToGlm(a)), 1e-6f)) << "sample " << i;
        }
        EXPECT_EQ(Vector4(Vector3(1, 2, 3), 1.0f).ToVector3(), Vector3(1, 2, 3));
    }

    TEST(Vector2, LengthAndArithmetic) {
        // The 3-4-5 triangle, and component-wise operators.
        const Vector2 v(3, 4);
        EXPECT_FLOAT_EQ(v.Length(), 5.0f);
        EXPECT_EQ(v.LengthSquared(), 25.0f);
        EXPECT_EQ(v + Vector2(1, 1), Vector2(4, 5));
        EXPECT_EQ(v - Vector2(1, 1), Vector2(2, 3));
        EXPECT_EQ(v * 2.0f, Vector2(6, 8));
        EXPECT_EQ(v / 2.0f, Vector2(1.5f, 2));
        EXPECT_EQ(v[1], 4.0f);
    }

    TEST(Maths, DegreesAndRadians_RoundTrip) {
        // 180 degrees is pi; Clamp bounds on both sides.
        EXPECT_FLOAT_EQ(DegreesToRadians(180.0f), PI);
        EXPECT_FLOAT_EQ(RadiansToDegrees(PI / 2.0f), 90.0f);
        EXPECT_FLOAT_EQ(DegreesToRadians(57.0f), glm::radians(57.0f));
        EXPECT_EQ(Clamp(5, 0, 3), 3);
        EXPECT_EQ(Clamp(-1, 0, 3), 0);
        EXPECT_EQ(Clamp(2, 0, 3), 2);
    }
}  // namespace VectorTests
