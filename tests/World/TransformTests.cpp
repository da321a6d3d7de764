// Transform's model matrix and axes, and CollisionDetection::BuildRayFromModelMatrix, against GLM.
#include "CollisionDetection.h"
#include "Matrix4.h"
#include "Quaternion.h"
#include "Vector3.h"
#include "Ray.h"
#include "Transform.h"
#include "Support/RandomScene.h"
#include "WorldTestNames.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace TransformTests {
    using namespace WorldTestNames;

    constexpr float Rt2 = 0.70710678f;

    glm::dvec3 ToGlm(const Vector3& v) { return {v.x, v.y, v.z}; }


    using RandomScene::RandomUnitVector;

    // Component-wise within tol.
    testing::AssertionResult VecNear(const Vector3& a, const glm::dvec3& b, double tol) {
        for (int i = 0; i < 3; ++i) {
            if (!(std::fabs(double(a[i]) - b[i]) <= tol)) {
                return testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x
                                                   << ", " << b.y << ", " << b.z << "), tol " << tol;
            }
        }
        return testing::AssertionSuccess();
    }

    // A random transform and the same one built with GLM: translate * rotate * scale.
    struct Pose {
        Transform transform;
        glm::dmat4 glmModel{1.0};
    };
    Pose RandomPose(std::mt19937& rng, float minScale, float maxScale) {
        Pose p;
        const Vector3 pos(Uniform(rng, -1000.0f, 1000.0f), Uniform(rng, -1000.0f, 1000.0f), Uniform(rng, -1000.0f, 1000.0f));
        const Vector3 axis = RandomUnitVector(rng);
        const float degrees = Uniform(rng, -360.0f, 360.0f);
        const Vector3 scale(Uniform(rng, minScale, maxScale), Uniform(rng, minScale, maxScale), Uniform(rng, minScale, maxScale));
        p.transform.SetPosition(pos).SetOrientation(Quaternion::AxisAngleToQuaternion(axis, degrees)).SetScale(scale);
        p.glmModel = glm::translate(glm::dmat4(1.0), ToGlm(pos)) *
                     glm::mat4_cast(glm::angleAxis(glm::radians(double(degrees)), ToGlm(axis))) *
                     glm::scale(glm::dmat4(1.0), ToGlm(scale));
        return p;
    }

    TEST(TransformAxes, YawPlus45AboutYLooksForwardAndLeft) {
        // Top view, -Z ahead: turned 45 degrees anticlockwise (to the left), forward is (-1, 0, -1)/sqrt2.
        // The tutorial's text negates the third ROW and gets (0.7071, 0, -0.7071); that row belongs
        // to the transpose (the inverse rotation, turned right). For M * v matrices the axis is the
        // third COLUMN.
        Transform t;
        t.SetOrientation(Quaternion::AxisAngleToQuaternion(Vector3(0, 1, 0), 45.0f));
        // 1e-6: float sin/cos of 45 degrees.
        EXPECT_TRUE(VecNear(t.GetForward(), {-Rt2, 0.0, -Rt2}, 1e-6));
        EXPECT_TRUE(VecNear(t.GetRight(), {Rt2, 0.0, -Rt2}, 1e-6));
        EXPECT_TRUE(VecNear(t.GetUp(), {0.0, 1.0, 0.0}, 1e-6));

        const Matrix4 model = Matrix4::Translation(Vector3(3, 4, 5)) * Matrix4::Rotation(45.0f, Vector3(0, 1, 0));
        const Ray r = CD::BuildRayFromModelMatrix(model);
        ASSERT_TRUE(r.IsValid());
        EXPECT_TRUE(VecNear(r.GetDirection(), {-Rt2, 0.0, -Rt2}, 1e-6));
        EXPECT_TRUE(VecNear(r.GetPosition(), {3.0, 4.0, 5.0}, 0.0));

        // The row the tutorial reads really is the other direction.
        const Vector3 row = model.GetRow(2).ToVector3();
        EXPECT_TRUE(VecNear(-row, {Rt2, 0.0, -Rt2}, 1e-6));

        // GLM agrees: rotate(45 deg, Y) applied to -Z.
        const glm::dvec4 glmForward =
            glm::rotate(glm::dmat4(1.0), glm::radians(45.0), glm::dvec3(0, 1, 0)) * glm::dvec4(0, 0, -1, 0);
        EXPECT_TRUE(VecNear(r.GetDirection(), glm::dvec3(glmForward), 1e-6));
    }

    TEST(TransformAxes, IdentityLooksDownNegativeZ) {
        // An unrotated object: right +X, up +Y, forward -Z (OpenGL).
        const Transform t;
        EXPECT_TRUE(VecNear(t.GetRight(), {1, 0, 0}, 0.0));
        EXPECT_TRUE(VecNear(t.GetUp(), {0, 1, 0}, 0.0));
        EXPECT_TRUE(VecNear(t.GetForward(), {0, 0, -1}, 0.0));
        const Ray r = CD::BuildRayFromModelMatrix(t.GetMatrix());
        EXPECT_TRUE(VecNear(r.GetDirection(), {0, 0, -1}, 0.0));
        EXPECT_TRUE(VecNear(r.GetPosition(), {0, 0, 0}, 0.0));
    }

    TEST(TransformMatrix, EqualsGlmTranslateRotateScale) {
        // Random position, axis-angle orientation and non-uniform scale.
        std::mt19937 rng(3001);
        for (int i = 0; i < 500; ++i) {
            const Pose p = RandomPose(rng, 0.01f, 100.0f);
            const Matrix4& m = p.transform.GetMatrix();
            double maxAbs = 1.0;
            for (int c = 0; c < 4; ++c) {
                for (int r = 0; r < 4; ++r) {
                    maxAbs = std::max(maxAbs, std::fabs(p.glmModel[c][r]));
                }
            }
            for (int c = 0; c < 4; ++c) {
                for (int r = 0; r < 4; ++r) {
                    // 1e-5 of the largest element (the position or the largest scale).
                    ASSERT_NEAR(m.array[c * 4 + r], p.glmModel[c][r], 1e-5 * maxAbs) << "row " << r << " col " << c;
                }
            }
        }
    }

    TEST(TransformAxes, AreNormalisedColumnsOfGlmModel) {
        // Random scaled poses: each axis is the matching model column divided by its length.
        std::mt19937 rng(3002);
        for (int i = 0; i < 500; ++i) {
            const Pose p = RandomPose(rng, 0.01f, 100.0f);
            const glm::dvec3 right = glm::normalize(glm::dvec3(p.glmModel[0]));
            const glm::dvec3 up = glm::normalize(glm::dvec3(p.glmModel[1]));
            const glm::dvec3 forward = -glm::normalize(glm::dvec3(p.glmModel[2]));
            // 1e-5: float rotation and normalisation.
            EXPECT_TRUE(VecNear(p.transform.GetRight(), right, 1e-5));
            EXPECT_TRUE(VecNear(p.transform.GetUp(), up, 1e-5));
            EXPECT_TRUE(VecNear(p.transform.GetForward(), forward, 1e-5));
        }
    }

    TEST(TransformAxes, FormRightHandedOrthonormalBasis) {
        // Right x Up = +Z (backwards), so Right x Up = -Forward, for any orientation and scale.
        std::mt19937 rng(3003);
        for (int i = 0; i < 500; ++i) {
            const Pose p = RandomPose(rng, 0.1f, 10.0f);
            const Vector3 r = p.transform.GetRight();
            const Vector3 u = p.transform.GetUp();
            const Vector3 f = p.transform.GetForward();
            // 1e-5: float rounding of a rotation.
            EXPECT_NEAR(r.Length(), 1.0f, 1e-5f);
            EXPECT_NEAR(u.Length(), 1.0f, 1e-5f);
            EXPECT_NEAR(f.Length(), 1.0f, 1e-5f);
            EXPECT_NEAR(Vector3::Dot(r, u), 0.0f, 1e-5f);
            EXPECT_NEAR(Vector3::Dot(u, f), 0.0f, 1e-5f);
            EXPECT_NEAR(Vector3::Dot(f, r), 0.0f, 1e-5f);
            EXPECT_TRUE(VecNear(Vector3::Cross(r, u), ToGlm(-f), 1e-5));
        }
    }

    TEST(ModelMatrixRay, ScaledMatrixStillGivesUnitDirectionFromTranslation) {
        // Objects stretched 0.01x to 100x per axis: the forward ray is unit length, starts at the
        // translation and points where the unscaled object looks.
        std::mt19937 rng(3004);
        for (int i = 0; i < 500; ++i) {
            const Pose p = RandomPose(rng, 0.01f, 100.0f);
            const Ray r = CD::BuildRayFromModelMatrix(p.transform.GetMatrix());
            ASSERT_TRUE(r.IsValid());
            // A few ulps of 1.
            EXPECT_NEAR(r.GetDirection().Length(), 1.0f, 1e-6f);
            // The translation is copied exactly.
            EXPECT_TRUE(VecNear(r.GetPosition(), glm::dvec3(p.glmModel[3]), 0.0));
            const glm::dvec3 forward = -glm::normalize(glm::dvec3(p.glmModel[2]));
            // 1e-5: float rotation and normalisation.
            EXPECT_TRUE(VecNear(r.GetDirection(), forward, 1e-5));
            EXPECT_TRUE(VecNear(r.GetDirection(), ToGlm(p.transform.GetForward()), 1e-6));
        }
    }

    TEST(ModelMatrixRay, UniformScaleDoesNotChangeDirection) {
        // The same rotation at scale 1 and at scale 37: one direction.
        std::mt19937 rng(3005);
        for (int i = 0; i < 200; ++i) {
            const Vector3 axis = RandomUnitVector(rng);
            const float degrees = Uniform(rng, -180.0f, 180.0f);
            const Matrix4 rot = Matrix4::Rotation(degrees, axis);
            const Ray unit = CD::BuildRayFromModelMatrix(rot);
            const Ray scaled = CD::BuildRayFromModelMatrix(rot * Matrix4::Scale(Vector3(37, 37, 37)));
            // 1e-6: one extra rounding from the scale.
            EXPECT_TRUE(VecNear(scaled.GetDirection(), ToGlm(unit.GetDirection()), 1e-6));
        }
    }

    TEST(TransformOrientation, NonUnitQuaternionIsNormalised) {
        // A quaternion of length 3 gives the same rotation as the unit one.
        const Quaternion unit = Quaternion::AxisAngleToQuaternion(Vector3(1, 2, 3), 70.0f);
        Transform a;
        Transform b;
        a.SetOrientation(unit);
        b.SetOrientation(Quaternion(unit.x * 3, unit.y * 3, unit.z * 3, unit.w * 3));
        // 1e-6: a few ulps.
        EXPECT_NEAR(b.GetOrientation().Length(), 1.0f, 1e-6f);
        EXPECT_TRUE(VecNear(b.GetForward(), ToGlm(a.GetForward()), 1e-6));
        EXPECT_TRUE(VecNear(b.GetRight(), ToGlm(a.GetRight()), 1e-6));
    }
}
