// Camera rays against GLM as the oracle: the hand-built inverse view and projection, Unproject
// and BuildRayFromMouse. GLM runs in double precision so that its own rounding is negligible and
// every tolerance below measures the engine's float arithmetic alone.
#include "Camera.h"
#include "Sampler.h"
#include "CollisionDetection.h"
#include "Matrix4.h"
#include "Vector2.h"
#include "Vector3.h"
#include "Ray.h"
#include "WorldTestNames.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace CameraRayTests {
    using namespace WorldTestNames;

    glm::dmat4 ToGlm(const Matrix4& m) {
        glm::dmat4 g(1.0);
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                g[c][r] = m.array[c * 4 + r];
            }
        }
        return g;
    }
    glm::dvec3 ToGlm(const Vector3& v) { return {v.x, v.y, v.z}; }

    double MaxAbs(const glm::dmat4& m) {
        double best = 0.0;
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                best = std::max(best, std::fabs(m[c][r]));
            }
        }
        return best;
    }

    // Every element within rel * max(1, largest |element| of the oracle): "relative" in the
    // matrix-norm sense, so a near-zero element is not asked for more digits than float has.
    testing::AssertionResult MatrixNear(const Matrix4& actual, const glm::dmat4& expected, double rel) {
        const double tol = rel * std::max(1.0, MaxAbs(expected));
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                const double diff = std::fabs(double(actual.array[c * 4 + r]) - expected[c][r]);
                if (!(diff <= tol)) {
                    return testing::AssertionFailure()
                           << "element (row " << r << ", col " << c << "): " << actual.array[c * 4 + r]
                           << " vs " << expected[c][r] << ", diff " << diff << " > tol " << tol;
                }
            }
        }
        return testing::AssertionSuccess();
    }

    // The view matrix the tutorial's Camera builds, written with GLM.
    glm::dmat4 GlmView(const Camera& c) {
        glm::dmat4 v = glm::rotate(glm::dmat4(1.0), glm::radians(-double(c.GetPitch())), glm::dvec3(1, 0, 0));
        v = glm::rotate(v, glm::radians(-double(c.GetYaw())), glm::dvec3(0, 1, 0));
        return glm::translate(v, -ToGlm(c.GetPosition()));
    }
    glm::dmat4 GlmProjection(const Camera& c, double aspect) {
        return glm::perspective(glm::radians(double(c.GetFieldOfVision())), aspect, double(c.GetNearPlane()),
                                double(c.GetFarPlane()));
    }
    // The camera's forward (-Z of its model matrix Ry(yaw) * Rx(pitch)) and up (+Y).
    glm::dvec3 GlmForward(const Camera& c) {
        return glm::dvec3(glm::inverse(GlmView(c)) * glm::dvec4(0, 0, -1, 0));
    }
    glm::dvec3 GlmUp(const Camera& c) { return glm::dvec3(glm::inverse(GlmView(c)) * glm::dvec4(0, 1, 0, 0)); }


    // A random pose with well-separated planes: position in a 200-unit cube, pitch within
    // +-89 degrees, any yaw (negative and past 360 included), fov 20-100, near 0.1-2,
    // far/near 10-1000.
    Camera RandomCamera(std::mt19937& rng) {
        Camera c(Uniform(rng, -89.0f, 89.0f), Uniform(rng, -360.0f, 720.0f),
                 Vector3(Uniform(rng, -100.0f, 100.0f), Uniform(rng, -100.0f, 100.0f), Uniform(rng, -100.0f, 100.0f)));
        const float nearPlane = Uniform(rng, 0.1f, 2.0f);
        c.SetFieldOfVision(Uniform(rng, 20.0f, 100.0f));
        c.SetNearPlane(nearPlane);
        c.SetFarPlane(nearPlane * Uniform(rng, 10.0f, 1000.0f));
        return c;
    }
    Vector2 RandomScreen(std::mt19937& rng) {
        return {std::floor(Uniform(rng, 64.0f, 3840.0f)), std::floor(Uniform(rng, 64.0f, 2160.0f))};
    }

    // Distance from point p to the line through the ray.
    double DistanceToLine(const Ray& r, const glm::dvec3& p) {
        const glm::dvec3 o = ToGlm(r.GetPosition());
        const glm::dvec3 d = glm::normalize(ToGlm(r.GetDirection()));
        const glm::dvec3 op = p - o;
        return glm::length(op - d * glm::dot(op, d));
    }

    // glm::unProjectNO with our top-left pixel origin (GL windows count y from the bottom).
    glm::dvec3 GlmUnproject(const Vector3& screenPos, const Camera& c, const Vector2& screen) {
        const double aspect = double(screen.x) / double(screen.y);
        return glm::unProjectNO(glm::dvec3(screenPos.x, double(screen.y) - screenPos.y, screenPos.z), GlmView(c),
                                GlmProjection(c, aspect), glm::dvec4(0, 0, screen.x, screen.y));
    }

    // ---- Inverse view -------------------------------------------------------------------------

    TEST(CameraInverseView, EqualsGeneralInverseOfBuildViewMatrix) {
        // A camera anywhere, looking anywhere: its model matrix undoes its view matrix.
        std::mt19937 rng(1001);
        for (int i = 0; i < 500; ++i) {
            const Camera c = RandomCamera(rng);
            const Matrix4 inv = CD::GenerateInverseView(c);
            // 1e-5 of the largest element (the position): a few float roundings of R and T.
            ASSERT_TRUE(MatrixNear(inv, glm::inverse(ToGlm(c.BuildViewMatrix())), 1e-5))
                << "pitch " << c.GetPitch() << " yaw " << c.GetYaw();
        }
    }

    TEST(CameraInverseView, EqualsInverseOfGlmViewFromPitchYawPosition) {
        // Same poses, but the oracle builds the view itself from pitch, yaw and position.
        std::mt19937 rng(1002);
        for (int i = 0; i < 500; ++i) {
            const Camera c = RandomCamera(rng);
            // 1e-5 of the largest element, as above.
            ASSERT_TRUE(MatrixNear(CD::GenerateInverseView(c), glm::inverse(GlmView(c)), 1e-5))
                << "pitch " << c.GetPitch() << " yaw " << c.GetYaw();
        }
    }

    TEST(CameraInverseView, TranslationIsCameraPositionAndRotationIsGlmsToFloatPrecision) {
        // The inverse view is the camera's model matrix: origin at the camera, a rigid rotation
        // equal to GLM's element by element.
        std::mt19937 rng(1003);
        for (int i = 0; i < 200; ++i) {
            const Camera c = RandomCamera(rng);
            const Matrix4 inv = CD::GenerateInverseView(c);
            const Vector3 p = inv.GetPositionVector();
            // 1e-6 relative: the position is copied, not computed.
            EXPECT_NEAR(p.x, c.GetPosition().x, 1e-6 * (1.0 + std::fabs(c.GetPosition().x)));
            EXPECT_NEAR(p.y, c.GetPosition().y, 1e-6 * (1.0 + std::fabs(c.GetPosition().y)));
            EXPECT_NEAR(p.z, c.GetPosition().z, 1e-6 * (1.0 + std::fabs(c.GetPosition().z)));
            const glm::dmat3 r(ToGlm(inv));
            const glm::dmat3 expected(glm::inverse(GlmView(c)));
            for (int a = 0; a < 3; ++a) {
                for (int b = 0; b < 3; ++b) {
                    // 1e-6 absolute on the rotation alone (entries in [-1, 1]): float trig of
                    // angles up to 720 degrees, where a float angle carries ~1e-6 rad.
                    EXPECT_NEAR(r[a][b], expected[a][b], 1e-6) << "column " << a << " row " << b;
                }
            }
            const glm::dmat3 rtr = glm::transpose(r) * r;
            for (int a = 0; a < 3; ++a) {
                for (int b = 0; b < 3; ++b) {
                    // 1e-5: R^T R = I up to float rounding of the sines and cosines.
                    EXPECT_NEAR(rtr[a][b], a == b ? 1.0 : 0.0, 1e-5);
                }
            }
            EXPECT_EQ(inv(3, 0), 0.0f);
            EXPECT_EQ(inv(3, 1), 0.0f);
            EXPECT_EQ(inv(3, 2), 0.0f);
            EXPECT_EQ(inv(3, 3), 1.0f);
        }
    }

    // ---- Inverse projection -------------------------------------------------------------------

    TEST(CameraInverseProjection, EqualsGlmInverseOfPerspective) {
        // Frusta from narrow to wide, tall to panoramic, shallow to deep.
        std::mt19937 rng(1004);
        for (int i = 0; i < 1000; ++i) {
            const float aspect = Uniform(rng, 0.25f, 4.0f);
            const float fov = Uniform(rng, 10.0f, 120.0f);
            const float nearPlane = std::exp(Uniform(rng, std::log(0.01f), std::log(10.0f)));
            const float farPlane = nearPlane * std::exp(Uniform(rng, std::log(2.0f), std::log(1e4f)));
            const Matrix4 inv = CD::GenerateInverseProjection(aspect, fov, nearPlane, farPlane);
            const glm::dmat4 expected = glm::inverse(
                glm::perspective(glm::radians(double(fov)), double(aspect), double(nearPlane), double(farPlane)));
            // 1e-5 of the largest element: the closed form has a handful of float operations.
            ASSERT_TRUE(MatrixNear(inv, expected, 1e-5))
                << "aspect " << aspect << " fov " << fov << " near " << nearPlane << " far " << farPlane;
        }
    }

    TEST(CameraInverseProjection, UndoesTheCamerasOwnProjection) {
        // Inverse projection times the camera's projection is the identity.
        std::mt19937 rng(1005);
        for (int i = 0; i < 200; ++i) {
            const Camera c = RandomCamera(rng);
            const float aspect = Uniform(rng, 0.5f, 3.0f);
            const glm::dmat4 product =
                ToGlm(CD::GenerateInverseProjection(aspect, c.GetFieldOfVision(), c.GetNearPlane(), c.GetFarPlane())) *
                ToGlm(c.BuildProjectionMatrix(aspect));
            // 1e-4: two float matrices multiplied, the far/near ratio up to 1000 amplifies rounding.
            for (int col = 0; col < 4; ++col) {
                for (int row = 0; row < 4; ++row) {
                    EXPECT_NEAR(product[col][row], col == row ? 1.0 : 0.0, 1e-4);
                }
            }
        }
    }

    // ---- Unproject ----------------------------------------------------------------------------

    TEST(CameraUnproject, MatchesGlmUnprojectWithTopLeftPixelOrigin) {
        // Random pixels at random depths in [0, 1] for random cameras and windows.
        std::mt19937 rng(1006);
        double worst = 0.0;
        for (int i = 0; i < 2000; ++i) {
            const Camera c = RandomCamera(rng);
            const Vector2 screen = RandomScreen(rng);
            const Vector3 screenPos(Uniform(rng, 0.0f, screen.x), Uniform(rng, 0.0f, screen.y),
                                    i % 10 == 0 ? float(i % 20 == 0) : Uniform(rng, 0.0f, 1.0f));
            const Vector3 got = CD::Unproject(screenPos, c, screen);
            const glm::dvec3 expected = GlmUnproject(screenPos, c, screen);

            // Depth error is amplified by the projection: D = B / (A - ndc) gives
            // dD/D = d(ndc) * (f - n) * D / (2 f n), up to (f - n) / 2n at the far plane. Allow
            // 1e-6 (about 16 float ulps) of the point's distance from the camera times (1 + that
            // condition number), plus 2e-6 of the camera's distance from the world origin.
            const double n = c.GetNearPlane();
            const double f = c.GetFarPlane();
            const double viewDepth = -(GlmView(c) * glm::dvec4(expected, 1.0)).z;
            const double condition = (f - n) * viewDepth / (2.0 * f * n);
            const double dist = glm::length(expected - ToGlm(c.GetPosition()));
            const double tol = 1e-6 * (1.0 + dist) * (1.0 + condition) + 2e-6 * glm::length(ToGlm(c.GetPosition()));
            const double err = glm::length(ToGlm(got) - expected);
            worst = std::max(worst, err / tol);
            ASSERT_LE(err, tol) << "pixel (" << screenPos.x << ", " << screenPos.y << ") depth " << screenPos.z
                                << " screen " << screen.x << "x" << screen.y << " near " << n << " far " << f;
        }
        RecordProperty("worst_error_over_tolerance", std::to_string(worst));
    }

    TEST(CameraUnproject, DepthZeroIsOnNearPlaneAndDepthOneOnFarPlane) {
        // Depth-buffer convention: 0 at the near plane, 1 at the far plane (view z = -near, -far).
        std::mt19937 rng(1007);
        for (int i = 0; i < 300; ++i) {
            const Camera c = RandomCamera(rng);
            const Vector2 screen = RandomScreen(rng);
            const float x = Uniform(rng, 0.0f, screen.x);
            const float y = Uniform(rng, 0.0f, screen.y);
            const glm::dvec4 nearView = GlmView(c) * glm::dvec4(ToGlm(CD::Unproject({x, y, 0.0f}, c, screen)), 1.0);
            const glm::dvec4 farView = GlmView(c) * glm::dvec4(ToGlm(CD::Unproject({x, y, 1.0f}, c, screen)), 1.0);
            const double posScale = 1.0 + glm::length(ToGlm(c.GetPosition()));
            // Near: 1e-5 of the camera's distance from the origin (float position rounding).
            EXPECT_NEAR(nearView.z, -c.GetNearPlane(), 1e-5 * posScale);
            // Far: condition number (f - n) / 2n times float epsilon, relative to far.
            const double cond = (c.GetFarPlane() - c.GetNearPlane()) / (2.0 * c.GetNearPlane());
            EXPECT_NEAR(farView.z, -c.GetFarPlane(), 1e-5 * (c.GetFarPlane() * (1.0 + cond) + posScale));
        }
    }

    // ---- BuildRayFromMouse --------------------------------------------------------------------

    TEST(CameraMouseRay, StartsOnNearPlaneWithUnitDirection) {
        // Any pixel: the ray's origin has view-space z = -near and its direction is unit length.
        std::mt19937 rng(1008);
        for (int i = 0; i < 1000; ++i) {
            const Camera c = RandomCamera(rng);
            const Vector2 screen = RandomScreen(rng);
            const Vector2 mouse(Uniform(rng, 0.0f, screen.x), Uniform(rng, 0.0f, screen.y));
            const Ray r = CD::BuildRayFromMouse(c, mouse, screen);
            ASSERT_TRUE(r.IsValid());
            const glm::dvec4 originView = GlmView(c) * glm::dvec4(ToGlm(r.GetPosition()), 1.0);
            // 1e-5 of the camera's distance from the world origin: float rounding of positions.
            EXPECT_NEAR(originView.z, -c.GetNearPlane(), 1e-5 * (1.0 + glm::length(ToGlm(c.GetPosition()))));
            // A few ulps of 1.
            EXPECT_NEAR(r.GetDirection().Length(), 1.0f, 1e-6f);
            // Towards the far plane: the direction has a positive forward component.
            EXPECT_GT(glm::dot(ToGlm(r.GetDirection()), GlmForward(c)), 0.0);
        }
    }

    TEST(CameraMouseRay, CameraAtOriginStartsExactlyOnNearPlane) {
        // Camera at the world origin, where float positions are finest: the origin's view depth
        // is the near distance itself, not the tutorial's NDC -0.99999 nor the eye.
        std::mt19937 rng(1012);
        for (int i = 0; i < 500; ++i) {
            Camera c = RandomCamera(rng);
            c.SetPosition(Vector3(0, 0, 0));
            const Vector2 screen = RandomScreen(rng);
            const Vector2 mouse(Uniform(rng, 0.0f, screen.x), Uniform(rng, 0.0f, screen.y));
            const Ray r = CD::BuildRayFromMouse(c, mouse, screen);
            const glm::dvec4 originView = GlmView(c) * glm::dvec4(ToGlm(r.GetPosition()), 1.0);
            // 1e-6 of the origin's distance from the eye (about 16 ulps of the rotated point);
            // NDC -0.99999 would put it about (f - n) / 2f * 1e-5 of that distance deeper.
            EXPECT_NEAR(originView.z, -c.GetNearPlane(), 1e-6 * glm::length(ToGlm(r.GetPosition())))
                << "near " << c.GetNearPlane() << " far " << c.GetFarPlane();
        }
    }

    TEST(CameraMouseRay, PassesThroughUnprojectedFarPoint) {
        // The ray from the near plane goes through the same pixel unprojected onto the far plane.
        std::mt19937 rng(1009);
        for (int i = 0; i < 1000; ++i) {
            const Camera c = RandomCamera(rng);
            const Vector2 screen = RandomScreen(rng);
            const Vector2 mouse(Uniform(rng, 0.0f, screen.x), Uniform(rng, 0.0f, screen.y));
            const Ray r = CD::BuildRayFromMouse(c, mouse, screen);
            const glm::dvec3 farPoint = GlmUnproject(Vector3(mouse.x, mouse.y, 1.0f), c, screen);
            const double dist = glm::length(farPoint - ToGlm(r.GetPosition()));
            // Lateral error only (depth error moves the point along the ray): 1e-5 of the distance
            // travelled plus float rounding of the camera position.
            EXPECT_LE(DistanceToLine(r, farPoint), 1e-5 * dist + 1e-5 * (1.0 + glm::length(ToGlm(c.GetPosition()))));
            EXPECT_GT(glm::dot(farPoint - ToGlm(r.GetPosition()), ToGlm(r.GetDirection())), 0.0);
        }
    }

    TEST(CameraMouseRay, CentrePixelRayIsCameraForward) {
        // The middle of the window looks straight down the camera's -Z, from near units ahead.
        std::mt19937 rng(1010);
        for (int i = 0; i < 500; ++i) {
            const Camera c = RandomCamera(rng);
            const Vector2 screen = RandomScreen(rng);
            const Ray r = CD::BuildRayFromMouse(c, screen * 0.5f, screen);
            const glm::dvec3 forward = GlmForward(c);
            // 1e-5 per component: float rounding of the unprojected points divided by their distance.
            EXPECT_NEAR(r.GetDirection().x, forward.x, 1e-5);
            EXPECT_NEAR(r.GetDirection().y, forward.y, 1e-5);
            EXPECT_NEAR(r.GetDirection().z, forward.z, 1e-5);
            const glm::dvec3 expectedOrigin = ToGlm(c.GetPosition()) + forward * double(c.GetNearPlane());
            EXPECT_LE(glm::length(ToGlm(r.GetPosition()) - expectedOrigin),
                      1e-5 * (1.0 + glm::length(ToGlm(c.GetPosition()))));
        }
    }

    TEST(CameraMouseRay, TopLeftPixelOriginMeansSmallYLooksUp) {
        // Pixel y counts down from the top: the top edge looks above forward, the bottom below.
        Camera c(10.0f, 30.0f, Vector3(1, 2, 3));
        const Vector2 screen(800, 600);
        const glm::dvec3 up = GlmUp(c);
        const Ray top = CD::BuildRayFromMouse(c, Vector2(400, 0), screen);
        const Ray bottom = CD::BuildRayFromMouse(c, Vector2(400, 600), screen);
        EXPECT_GT(glm::dot(ToGlm(top.GetDirection()), up), 0.0);
        EXPECT_LT(glm::dot(ToGlm(bottom.GetDirection()), up), 0.0);
        // Half the vertical field of view each way (1e-4 radians: float rounding).
        const double halfFov = glm::radians(double(c.GetFieldOfVision())) * 0.5;
        EXPECT_NEAR(std::acos(glm::dot(ToGlm(top.GetDirection()), GlmForward(c))), halfFov, 1e-4);
        // x counts right: the left edge leans against the camera's right axis.
        const glm::dvec3 right = glm::cross(GlmForward(c), up);
        const Ray left = CD::BuildRayFromMouse(c, Vector2(0, 300), screen);
        EXPECT_LT(glm::dot(ToGlm(left.GetDirection()), right), 0.0);
    }

    TEST(CameraMouseRay, RoundTripProjectedPointLiesOnRay) {
        // A world point in the frustum, projected by GLM to a pixel: the mouse ray there meets it.
        std::mt19937 rng(1011);
        for (int i = 0; i < 1000; ++i) {
            const Camera c = RandomCamera(rng);
            const Vector2 screen = RandomScreen(rng);
            const double aspect = double(screen.x) / double(screen.y);
            // A view-space point within 90% of the frustum's width and height, between the planes.
            const double n = c.GetNearPlane();
            const double f = c.GetFarPlane();
            const double depth = n + (f - n) * double(Uniform(rng, 0.0f, 1.0f));
            const double halfH = depth * std::tan(glm::radians(double(c.GetFieldOfVision())) * 0.5);
            const glm::dvec4 viewPoint(halfH * aspect * double(Uniform(rng, -0.9f, 0.9f)),
                                       halfH * double(Uniform(rng, -0.9f, 0.9f)), -depth, 1.0);
            const glm::dvec3 world = glm::dvec3(glm::inverse(GlmView(c)) * viewPoint);
            const glm::dvec3 window = glm::projectNO(world, GlmView(c), GlmProjection(c, aspect),
                                                     glm::dvec4(0, 0, screen.x, screen.y));
            const Vector2 mouse(float(window.x), float(double(screen.y) - window.y));
            const Ray r = CD::BuildRayFromMouse(c, mouse, screen);
            const double along = glm::dot(world - ToGlm(r.GetPosition()), ToGlm(r.GetDirection()));
            EXPECT_GE(along, -1e-4 * (1.0 + glm::length(ToGlm(c.GetPosition()))));  // ahead of the origin
            // 1e-5 of the point's distance (pixel rounding to float is ~1e-7 of the window) plus
            // float rounding of the camera position.
            EXPECT_LE(DistanceToLine(r, world),
                      1e-5 * glm::length(world - ToGlm(r.GetPosition())) +
                          1e-5 * (1.0 + glm::length(ToGlm(c.GetPosition()))))
                << "iteration " << i;
        }
    }
}
