#include "MathsTestSupport.h"

#include "Matrix3.h"
#include "Matrix4.h"
#include "Quaternion.h"

#include <glm/gtc/matrix_transform.hpp>

namespace QuaternionTests {
    using namespace NCL::Maths;
    using namespace MathsTestSupport;

    namespace QuaternionTestsHelpers {
        // a - b wrapped into (-180, 180]: how far apart two angles are, in degrees.
        float AngleDifference(float a, float b) {
            float d = std::fmod(a - b, 360.0f);
            if (d > 180.0f) {
                d -= 360.0f;
            } else if (d <= -180.0f) {
                d += 360.0f;
            }
            return d;
        }
        ::testing::AssertionResult QuaternionNear(const Quaternion& a, const glm::quat& b, float tolerance) {
            const float d =
                std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z), std::fabs(a.w - b.w)});
            if (d <= tolerance) {
                return ::testing::AssertionSuccess();
            }
            return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w
                                                 << ") vs glm (" << b.x << ", " << b.y << ", " << b.z << ", " << b.w
                                                 << "), max difference " << d;
        }
        // A rotation of angle near 180 degrees about an axis near `axis`: its matrix has a trace near
        // -1, so the Matrix3 conversion must take the branch for that axis's largest diagonal element.
        Quaternion NearHalfTurn(std::mt19937& rng, const Vector3& axis) {
            const Vector3 a = (axis + RandomVector(rng, -0.2f, 0.2f)).Normalised();
            return Quaternion::AxisAngleToQuaternion(a, Uniform(rng, 160.0f, 200.0f));
        }
    }

    TEST(Quaternion, DefaultIsIdentity) {
        // (0, 0, 0, 1): leaves vectors where they are, identity matrix.
        const Quaternion q;
        EXPECT_EQ(q * Vector3(1, 2, 3), Vector3(1, 2, 3));
        EXPECT_TRUE(MatrixNearRel(q.ToMatrix4(), Matrix4(), 0.0f));
    }

    TEST(Quaternion, ToMatrix3_MatchesGlmMat3Cast) {
        // Uniformly random rotations against glm::mat3_cast; elements are at most 1, so 1e-6 allows a
        // few roundings.
        std::mt19937 rng(41);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion q = RandomOrientation(rng);
            EXPECT_TRUE(MatrixNearRel(q.ToMatrix3(), glm::mat3_cast(ToGlm(q)), 1e-6f)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(Matrix3(q), glm::mat3_cast(ToGlm(q)), 1e-6f)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(q.ToMatrix4(), glm::mat4_cast(ToGlm(q)), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Quaternion, RotateVector_MatchesGlmAndMatrix) {
        // q * v against glm's q * v and against the rotation matrix applied to v; 1e-6 of |v|.
        std::mt19937 rng(42);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion q = RandomOrientation(rng);
            const Vector3 v = RandomVector(rng, -10.0f, 10.0f);
            EXPECT_TRUE(VectorNearRel(q * v, ToGlm(q) * ToGlm(v), 1e-6f)) << "sample " << i;
            EXPECT_TRUE(VectorNearRel(q * v, q.ToMatrix3() * v, 1e-6f)) << "sample " << i;
            EXPECT_TRUE(NearRel((q * v).Length(), v.Length(), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Quaternion, AxisAngle_MatchesGlmAngleAxis) {
        // Random axes of any length, angles in [-720, 720] degrees, against glm::angleAxis of the unit
        // axis; components are at most 1, so 2e-6 allows the rounding of sin and cos.
        std::mt19937 rng(43);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 axis = RandomUnitVector(rng);
            const float length = Uniform(rng, 0.01f, 50.0f);
            const float degrees = Uniform(rng, -720.0f, 720.0f);
            const Quaternion q = Quaternion::AxisAngleToQuaternion(axis * length, degrees);
            const glm::quat expected = glm::angleAxis(glm::radians(degrees), ToGlm(axis));
            EXPECT_TRUE(QuaternionTestsHelpers::QuaternionNear(q, expected, 2e-6f)) << "sample " << i;
            EXPECT_TRUE(NearRel(q.Length(), 1.0f, 1e-6f)) << "sample " << i;
        }
    }

    TEST(Quaternion, AxisAngle_MatchesMatrixRotation) {
        // The quaternion for (axis, angle) gives the same matrix as Matrix4::Rotation(angle, axis).
        std::mt19937 rng(44);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 axis = RandomUnitVector(rng) * Uniform(rng, 0.1f, 10.0f);
            const float degrees = Uniform(rng, -360.0f, 360.0f);
            EXPECT_TRUE(MatrixNearRel(Quaternion::AxisAngleToQuaternion(axis, degrees).ToMatrix4(),
                                      Matrix4::Rotation(degrees, axis), 2e-6f))
                << "sample " << i;
        }
    }

    TEST(Quaternion, AxisAngle_ZeroAxisGivesIdentity) {
        // No axis, no rotation.
        EXPECT_EQ(Quaternion::AxisAngleToQuaternion(Vector3(0, 0, 0), 90.0f), Quaternion());
    }

    TEST(Quaternion, AxisAngle_PositiveAngleIsCounterClockwise) {
        // 90 degrees about +Y turns +X into -Z; about +X turns +Y into +Z.
        EXPECT_TRUE(VectorNearRel(Quaternion::AxisAngleToQuaternion(Vector3(0, 1, 0), 90.0f) * Vector3(1, 0, 0),
                                  Vector3(0, 0, -1), 1e-6f));
        EXPECT_TRUE(VectorNearRel(Quaternion::AxisAngleToQuaternion(Vector3(1, 0, 0), 90.0f) * Vector3(0, 1, 0),
                                  Vector3(0, 0, 1), 1e-6f));
    }

    TEST(Quaternion, HamiltonProduct_MatchesGlm) {
        // a * b component for component against glm's a * b.
        std::mt19937 rng(45);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion a = RandomOrientation(rng);
            const Quaternion b = RandomOrientation(rng);
            EXPECT_TRUE(QuaternionTestsHelpers::QuaternionNear(a * b, ToGlm(a) * ToGlm(b), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Quaternion, HamiltonProduct_AppliesRightOperandFirst) {
        // (a * b) v = a (b v), and its matrix is A B. With a = 90 about Y and b = 90 about X, +Y goes to
        // +Z under b, then to +X under a; in the other order +Y would go to +Z.
        std::mt19937 rng(46);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion a = RandomOrientation(rng);
            const Quaternion b = RandomOrientation(rng);
            const Vector3 v = RandomVector(rng, -5.0f, 5.0f);
            EXPECT_TRUE(VectorNearRel((a * b) * v, a * (b * v), 2e-6f)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel((a * b).ToMatrix3(), a.ToMatrix3() * b.ToMatrix3(), 2e-6f)) << "sample " << i;
        }
        const Quaternion a = Quaternion::AxisAngleToQuaternion(Vector3(0, 1, 0), 90.0f);
        const Quaternion b = Quaternion::AxisAngleToQuaternion(Vector3(1, 0, 0), 90.0f);
        EXPECT_TRUE(VectorNearRel((a * b) * Vector3(0, 1, 0), Vector3(1, 0, 0), 1e-6f));
        EXPECT_TRUE(VectorNearRel((b * a) * Vector3(0, 1, 0), Vector3(0, 0, 1), 1e-6f));
    }

    TEST(Quaternion, Conjugate_IsInverseRotation) {
        // q* undoes q, and q q* is the identity.
        std::mt19937 rng(47);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion q = RandomOrientation(rng);
            const Vector3 v = RandomVector(rng, -5.0f, 5.0f);
            EXPECT_TRUE(VectorNearRel(q.Conjugate() * (q * v), v, 2e-6f)) << "sample " << i;
            EXPECT_TRUE(SameRotation(q * q.Conjugate(), Quaternion(), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Quaternion, Normalised_GivesUnitLengthAndIdentityForZero) {
        // (0, 3, 0, 4) has length 5 and normalises to (0, 0.6, 0, 0.8); a zero quaternion becomes identity.
        const Quaternion q(0, 3, 0, 4);
        EXPECT_FLOAT_EQ(q.Length(), 5.0f);
        EXPECT_TRUE(QuaternionTestsHelpers::QuaternionNear(q.Normalised(), glm::quat(0.8f, 0.0f, 0.6f, 0.0f), 1e-7f));
        EXPECT_EQ(Quaternion(0, 0, 0, 0).Normalised(), Quaternion());
        Quaternion r(2, 0, 0, 0);
        r.Normalise();
        EXPECT_EQ(r, Quaternion(1, 0, 0, 0));
    }

    TEST(Quaternion, EulerAngles_AreYawThenPitchThenRollMatrices) {
        // EulerAnglesToQuaternion(pitch, yaw, roll) is Ry(yaw) Rx(pitch) Rz(roll).
        std::mt19937 rng(48);
        for (int i = 0; i < kSamples; ++i) {
            const float pitch = Uniform(rng, -180.0f, 180.0f);
            const float yaw = Uniform(rng, -180.0f, 180.0f);
            const float roll = Uniform(rng, -180.0f, 180.0f);
            const Matrix4 expected = Matrix4::Rotation(yaw, Vector3(0, 1, 0)) * Matrix4::Rotation(pitch, Vector3(1, 0, 0)) *
                                     Matrix4::Rotation(roll, Vector3(0, 0, 1));
            EXPECT_TRUE(MatrixNearRel(Quaternion::EulerAnglesToQuaternion(pitch, yaw, roll).ToMatrix4(), expected, 3e-6f))
                << "sample " << i;
        }
    }

    TEST(Quaternion, EulerAngles_MatchGlmYawPitchRollProduct) {
        // The same rotation built in glm as angleAxis(yaw, Y) * angleAxis(pitch, X) * angleAxis(roll, Z).
        std::mt19937 rng(49);
        for (int i = 0; i < kSamples; ++i) {
            const float pitch = Uniform(rng, -90.0f, 90.0f);
            const float yaw = Uniform(rng, -180.0f, 180.0f);
            const float roll = Uniform(rng, -180.0f, 180.0f);
            const glm::quat expected = glm::angleAxis(glm::radians(yaw), glm::vec3(0, 1, 0)) *
                                       glm::angleAxis(glm::radians(pitch), glm::vec3(1, 0, 0)) *
                                       glm::angleAxis(glm::radians(roll), glm::vec3(0, 0, 1));
            const Quaternion q = Quaternion::EulerAnglesToQuaternion(pitch, yaw, roll);
            EXPECT_TRUE(QuaternionTestsHelpers::QuaternionNear(q, expected, 2e-6f)) << "sample " << i;
        }
    }

    TEST(Quaternion, EulerRoundTrip_RecoversAngles) {
        // Pitch in [-85, 85], yaw and roll in (-180, 180): ToEuler gives back the same three angles;
        // 0.01 degrees allows float rounding amplified by up to 1 / cos(85) ~ 11 near the poles.
        std::mt19937 rng(50);
        for (int i = 0; i < kSamples; ++i) {
            const float pitch = Uniform(rng, -85.0f, 85.0f);
            const float yaw = Uniform(rng, -179.0f, 179.0f);
            const float roll = Uniform(rng, -179.0f, 179.0f);
            const Vector3 e = Quaternion::EulerAnglesToQuaternion(pitch, yaw, roll).ToEuler();
            EXPECT_NEAR(e.x, pitch, 0.01f) << "sample " << i;
            EXPECT_NEAR(QuaternionTestsHelpers::AngleDifference(e.y, yaw), 0.0f, 0.01f) << "sample " << i;
            EXPECT_NEAR(QuaternionTestsHelpers::AngleDifference(e.z, roll), 0.0f, 0.01f) << "sample " << i;
        }
    }

    TEST(Quaternion, EulerRoundTrip_ReproducesAnyRotation) {
        // Any rotation, including pitch near and at +-90 degrees (gimbal lock), comes back from
        // EulerAnglesToQuaternion(ToEuler()) as the same rotation to within 1e-5 rad, with pitch in
        // [-90, 90].
        std::mt19937 rng(51);
        for (int i = 0; i < kSamples; ++i) {
            Quaternion q = RandomOrientation(rng);
            if (i % 3 == 1) {
                const float pitch = (i % 2 ? 90.0f : -90.0f) + Uniform(rng, -0.01f, 0.01f);
                const float yaw = Uniform(rng, -180.0f, 180.0f);
                const float roll = Uniform(rng, -180.0f, 180.0f);
                q = Quaternion::EulerAnglesToQuaternion(pitch, yaw, roll);
            }
            const Vector3 e = q.ToEuler();
            EXPECT_GE(e.x, -90.0f) << "sample " << i;
            EXPECT_LE(e.x, 90.0f) << "sample " << i;
            EXPECT_TRUE(SameRotation(Quaternion::EulerAnglesToQuaternion(e.x, e.y, e.z), q, 1e-5f)) << "sample " << i;
        }
    }

    TEST(Quaternion, ToEuler_AtGimbalLockPutsAllTurnInYaw) {
        // Looking straight up or down, yaw and roll turn about the same world axis; ToEuler reports
        // pitch +-90, roll exactly 0, and the combined turn as yaw (yaw - roll looking up, yaw + roll
        // looking down), within 1e-3 degrees.
        std::mt19937 rng(55);
        for (int i = 0; i < kSamples; ++i) {
            const float pitch = (i % 2 == 0) ? 90.0f : -90.0f;
            const float yaw = Uniform(rng, -180.0f, 180.0f);
            const float roll = Uniform(rng, -180.0f, 180.0f);
            const Vector3 e = Quaternion::EulerAnglesToQuaternion(pitch, yaw, roll).ToEuler();
            EXPECT_NEAR(e.x, pitch, 1e-3f) << "sample " << i;
            EXPECT_EQ(e.z, 0.0f) << "sample " << i;
            const float combined = pitch > 0.0f ? yaw - roll : yaw + roll;
            EXPECT_NEAR(QuaternionTestsHelpers::AngleDifference(e.y, combined), 0.0f, 1e-3f) << "sample " << i;
        }
    }

    TEST(Quaternion, FromMatrix3_MatchesGlmQuatCast) {
        // Shoemake's conversion against glm::quat_cast, equal up to sign (q and -q are one rotation).
        std::mt19937 rng(52);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion q = RandomOrientation(rng);
            const Matrix3 m = q.ToMatrix3();
            const glm::quat g = glm::quat_cast(ToGlm(m));
            EXPECT_TRUE(SameRotation(Quaternion(m), Quaternion(g.x, g.y, g.z, g.w), 1e-5f)) << "sample " << i;
        }
    }

    TEST(Quaternion, Matrix3RoundTrip_RecoversQuaternionInEveryBranch) {
        // Quaternion(Matrix3(q)) = +-q for random rotations and for near half turns about X, Y and Z,
        // which drive the conversion through each of its four branches (trace > 0, or the largest of
        // the three diagonal elements); the result is unit length.
        std::mt19937 rng(53);
        const Vector3 axes[] = {Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)};
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion q =
                (i % 4 == 0) ? RandomOrientation(rng) : QuaternionTestsHelpers::NearHalfTurn(rng, axes[i % 4 - 1]);
            const Quaternion back{Matrix3(q)};
            EXPECT_TRUE(SameRotation(back, q, 1e-5f)) << "sample " << i;
            EXPECT_TRUE(NearRel(back.Length(), 1.0f, 1e-6f)) << "sample " << i;
        }
    }

    TEST(Quaternion, FromMatrix3_OfDriftedRotationIsUnit) {
        // A rotation matrix grown 0.1% by accumulated rounding still gives a unit quaternion, for the
        // same rotation to within the size of the drift (1e-3 rad; Shoemake's method is exact only for
        // orthonormal input).
        std::mt19937 rng(56);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion q = RandomOrientation(rng);
            const Matrix3 drifted = Matrix3::Scale(Vector3(1.001f, 1.001f, 1.001f)) * q.ToMatrix3();
            const Quaternion back{drifted};
            EXPECT_TRUE(NearRel(back.Length(), 1.0f, 1e-6f)) << "sample " << i;
            EXPECT_TRUE(SameRotation(back, q, 1e-3f)) << "sample " << i;
        }
    }

    TEST(Quaternion, FromMatrix4_UsesUpper3x3) {
        // The translation of a rigid transform does not change the rotation read from it.
        std::mt19937 rng(54);
        for (int i = 0; i < kSamples; ++i) {
            const Quaternion q = RandomOrientation(rng);
            const Matrix4 m = Matrix4::Translation(RandomVector(rng, -100.0f, 100.0f)) * q.ToMatrix4();
            EXPECT_TRUE(SameRotation(Quaternion(m), q, 1e-5f)) << "sample " << i;
        }
    }
}  // namespace QuaternionTests
