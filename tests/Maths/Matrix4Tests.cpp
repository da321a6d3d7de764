#include "MathsTestSupport.h"

#include "Matrix3.h"
#include "Matrix4.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

namespace Matrix4Tests {
    using namespace NCL::Maths;
    using namespace MathsTestSupport;

    namespace Matrix4TestsHelpers {
        // A matrix whose every element is a distinct value, to show an output was not written.
        Matrix4 Sentinel() {
            Matrix4 m;
            for (int i = 0; i < 16; ++i) {
                m.array[i] = 100.0f + static_cast<float>(i);
            }
            return m;
        }
        bool BitwiseEqual(const Matrix4& a, const Matrix4& b) {
            return std::memcmp(a.array, b.array, sizeof(a.array)) == 0;
        }
    }

    TEST(Matrix4, DefaultIsIdentity) {
        // 1s on the diagonal, 0s elsewhere, the same bits as glm::mat4(1).
        EXPECT_TRUE(MatrixNearRel(Matrix4(), glm::mat4(1.0f), 0.0f));
    }

    TEST(Matrix4, ElementAccess_IsColumnMajor) {
        // (row, column) reads array[column * 4 + row], glm's m[column][row].
        float e[16];
        for (int i = 0; i < 16; ++i) {
            e[i] = static_cast<float>(i);
        }
        const Matrix4 m(e);
        const glm::mat4 g = ToGlm(m);
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                EXPECT_EQ(m(r, c), static_cast<float>(c * 4 + r));
                EXPECT_EQ(m(r, c), g[c][r]);
            }
            EXPECT_TRUE(VectorNearRel(m.GetColumn(c), g[c], 0.0f));
            EXPECT_TRUE(VectorNearRel(m.GetRow(c), glm::row(g, c), 0.0f));
        }
    }

    TEST(Matrix4, SetColumn_WritesOneColumn) {
        // Column 2 replaced by (1, 2, 3, 4); the other twelve elements stay identity.
        Matrix4 m;
        m.SetColumn(2, Vector4(1, 2, 3, 4));
        EXPECT_EQ(m.GetColumn(2), Vector4(1, 2, 3, 4));
        EXPECT_EQ(m.GetColumn(0), Vector4(1, 0, 0, 0));
        EXPECT_EQ(m.GetColumn(1), Vector4(0, 1, 0, 0));
        EXPECT_EQ(m.GetColumn(3), Vector4(0, 0, 0, 1));
    }

    TEST(Matrix4, Transposed_MatchesGlm) {
        // Rows become columns, for random dense matrices.
        std::mt19937 rng(11);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix4 m = RandomWellConditionedMatrix4(rng);
            EXPECT_TRUE(MatrixNearRel(m.Transposed(), glm::transpose(ToGlm(m)), 0.0f)) << "sample " << i;
        }
    }

    TEST(Matrix4, Translation_MatchesGlmAndLivesInLastColumn) {
        // T(t) has t in array[12..14], where glUniformMatrix4fv expects it.
        std::mt19937 rng(12);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 t = RandomVector(rng, -100.0f, 100.0f);
            const Matrix4 m = Matrix4::Translation(t);
            EXPECT_TRUE(MatrixNearRel(m, glm::translate(glm::mat4(1.0f), ToGlm(t)), 0.0f)) << "sample " << i;
            EXPECT_EQ(m.GetPositionVector(), t);
        }
    }

    TEST(Matrix4, Scale_MatchesGlm) {
        // S(s) is diag(sx, sy, sz, 1).
        std::mt19937 rng(13);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 s = RandomVector(rng, -10.0f, 10.0f);
            EXPECT_TRUE(MatrixNearRel(Matrix4::Scale(s), glm::scale(glm::mat4(1.0f), ToGlm(s)), 0.0f)) << "sample " << i;
        }
    }

    TEST(Matrix4, Rotation_MatchesGlmRotate) {
        // Random axes of any length and angles in [-720, 720] degrees against glm::rotate; elements
        // are at most 1, so 2e-6 allows a few float roundings of sin and cos.
        std::mt19937 rng(14);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 axis = RandomUnitVector(rng) * Uniform(rng, 0.01f, 50.0f);
            const float degrees = Uniform(rng, -720.0f, 720.0f);
            const glm::mat4 expected = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), ToGlm(axis));
            EXPECT_TRUE(MatrixNearRel(Matrix4::Rotation(degrees, axis), expected, 2e-6f)) << "sample " << i;
        }
    }

    TEST(Matrix4, Rotation_PositiveAngleIsCounterClockwise) {
        // Right-handed: 90 degrees about +Y turns +X into -Z, and about +Z turns +X into +Y.
        EXPECT_TRUE(VectorNearRel(Matrix4::Rotation(90.0f, Vector3(0, 1, 0)) * Vector3(1, 0, 0), Vector3(0, 0, -1), 1e-6f));
        EXPECT_TRUE(VectorNearRel(Matrix4::Rotation(90.0f, Vector3(0, 0, 1)) * Vector3(1, 0, 0), Vector3(0, 1, 0), 1e-6f));
    }

    TEST(Matrix4, Rotation_ZeroAxisGivesIdentity) {
        // No axis, no rotation: identity rather than NaNs.
        EXPECT_TRUE(MatrixNearRel(Matrix4::Rotation(45.0f, Vector3(0, 0, 0)), Matrix4(), 0.0f));
    }

    TEST(Matrix4, Rotation_IsOrthonormal) {
        // R^T R = I with the translation column untouched.
        std::mt19937 rng(15);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix4 r = Matrix4::Rotation(Uniform(rng, -360.0f, 360.0f), RandomUnitVector(rng));
            EXPECT_TRUE(MatrixNearRel(r.Transposed() * r, Matrix4(), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Matrix4, Perspective_MatchesGlm) {
        // Vertical fov 10..170 degrees, aspect 0.25..4, near 0.01..10, far up to 10^4 x near, against
        // glm::perspective; 1e-5 of the largest element allows the float rounding of tan(fov / 2).
        std::mt19937 rng(16);
        for (int i = 0; i < kSamples; ++i) {
            const float fov = Uniform(rng, 10.0f, 170.0f);
            const float aspect = Uniform(rng, 0.25f, 4.0f);
            const float znear = Uniform(rng, 0.01f, 10.0f);
            const float zfar = znear * Uniform(rng, 2.0f, 1e4f);
            const glm::mat4 expected = glm::perspective(glm::radians(fov), aspect, znear, zfar);
            EXPECT_TRUE(MatrixNearRel(Matrix4::Perspective(znear, zfar, aspect, fov), expected, 1e-5f))
                << "sample " << i << ": fov " << fov << " aspect " << aspect << " near " << znear << " far " << zfar;
        }
    }

    TEST(Matrix4, Perspective_MapsNearAndFarPlanesToNdcMinusOneAndOne) {
        // A camera at the origin looking down -Z: z = -near lands on NDC z = -1, z = -far on +1, and the
        // top edge of the frustum at the near plane lands on NDC y = +1.
        const float znear = 0.5f;
        const float zfar = 200.0f;
        const float fov = 60.0f;
        const Matrix4 p = Matrix4::Perspective(znear, zfar, 16.0f / 9.0f, fov);
        EXPECT_TRUE(NearRel((p * Vector3(0, 0, -znear)).z, -1.0f, 1e-6f));
        EXPECT_TRUE(NearRel((p * Vector3(0, 0, -zfar)).z, 1.0f, 1e-5f));
        const float top = znear * std::tan(DegreesToRadians(fov * 0.5f));
        EXPECT_TRUE(NearRel((p * Vector3(0, top, -znear)).y, 1.0f, 1e-6f));
    }

    TEST(Matrix4, Orthographic_MatchesGlm) {
        // Random boxes, some not centred on the axis, against glm::ortho.
        std::mt19937 rng(17);
        for (int i = 0; i < kSamples; ++i) {
            const float left = Uniform(rng, -100.0f, 50.0f);
            const float right = left + Uniform(rng, 0.1f, 100.0f);
            const float bottom = Uniform(rng, -100.0f, 50.0f);
            const float top = bottom + Uniform(rng, 0.1f, 100.0f);
            const float znear = Uniform(rng, -10.0f, 10.0f);
            const float zfar = znear + Uniform(rng, 0.1f, 1000.0f);
            const glm::mat4 expected = glm::ortho(left, right, bottom, top, znear, zfar);
            EXPECT_TRUE(MatrixNearRel(Matrix4::Orthographic(left, right, bottom, top, znear, zfar), expected, 1e-6f))
                << "sample " << i;
        }
    }

    TEST(Matrix4, Orthographic_MapsBoxCornersToNdcCube) {
        // The corner (left, bottom, -near) goes to (-1, -1, -1) and (right, top, -far) to (1, 1, 1).
        const Matrix4 o = Matrix4::Orthographic(-4.0f, 12.0f, 1.0f, 7.0f, 0.5f, 80.0f);
        EXPECT_TRUE(VectorNearRel(o * Vector3(-4.0f, 1.0f, -0.5f), Vector3(-1, -1, -1), 1e-6f));
        EXPECT_TRUE(VectorNearRel(o * Vector3(12.0f, 7.0f, -80.0f), Vector3(1, 1, 1), 1e-6f));
    }

    TEST(Matrix4, BuildViewMatrix_MatchesGlmLookAt) {
        // Random eyes and targets in a 200 m cube, random up vectors at least ~6 degrees from the view
        // direction, against glm::lookAt; translations reach ~350, so 1e-5 of that is ~3.5e-3.
        std::mt19937 rng(18);
        int tested = 0;
        while (tested < kSamples) {
            const Vector3 eye = RandomVector(rng, -100.0f, 100.0f);
            const Vector3 target = RandomVector(rng, -100.0f, 100.0f);
            const Vector3 up = RandomUnitVector(rng);
            const Vector3 forward = (target - eye).Normalised();
            if ((target - eye).Length() < 1.0f || Vector3::Cross(forward, up).Length() < 0.1f) {
                continue;
            }
            const glm::mat4 expected = glm::lookAt(ToGlm(eye), ToGlm(target), ToGlm(up));
            EXPECT_TRUE(MatrixNearRel(Matrix4::BuildViewMatrix(eye, target, up), expected, 1e-5f)) << "sample " << tested;
            ++tested;
        }
    }

    TEST(Matrix4, BuildViewMatrix_PutsTargetOnNegativeZ) {
        // Eye at (3, 4, 5) looking at the origin: the origin ends up straight ahead, at (0, 0, -|eye|),
        // and the eye itself at the view-space origin.
        const Vector3 eye(3, 4, 5);
        const Matrix4 view = Matrix4::BuildViewMatrix(eye, Vector3(0, 0, 0));
        EXPECT_TRUE(VectorNearRel(view * Vector3(0, 0, 0), Vector3(0, 0, -eye.Length()), 1e-6f));
        EXPECT_TRUE(VectorNearRel(view * eye, Vector3(0, 0, 0), 1e-6f));
    }

    TEST(Matrix4, Inverse_MatchesGlmInverse) {
        // Dense, diagonally dominant random matrices (condition number below ~5) against glm::inverse;
        // 1e-5 of the largest element allows the rounding of two differently ordered cofactor sums.
        std::mt19937 rng(19);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix4 m = RandomWellConditionedMatrix4(rng);
            Matrix4 inv;
            ASSERT_TRUE(m.Inverse(inv)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(inv, glm::inverse(ToGlm(m)), 1e-5f)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(m * inv, Matrix4(), 1e-5f)) << "sample " << i;
        }
    }

    TEST(Matrix4, Inverse_OfModelAndProjectionMatricesMatchesGlm) {
        // The matrices the engine actually inverts: T R S model matrices and perspective projections
        // (for unprojecting the mouse), against glm::inverse.
        std::mt19937 rng(20);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix4 model = Matrix4::Translation(RandomVector(rng, -50.0f, 50.0f)) *
                                  Matrix4::Rotation(Uniform(rng, -180.0f, 180.0f), RandomUnitVector(rng)) *
                                  Matrix4::Scale(RandomVector(rng, 0.5f, 4.0f));
            Matrix4 inv;
            ASSERT_TRUE(model.Inverse(inv)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(inv, glm::inverse(ToGlm(model)), 1e-5f)) << "model sample " << i;

            const Matrix4 proj = Matrix4::Perspective(Uniform(rng, 0.1f, 1.0f), Uniform(rng, 100.0f, 1000.0f),
                                                      Uniform(rng, 0.5f, 2.5f), Uniform(rng, 30.0f, 110.0f));
            ASSERT_TRUE(proj.Inverse(inv)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(inv, glm::inverse(ToGlm(proj)), 1e-5f)) << "projection sample " << i;
        }
    }

    TEST(Matrix4, Inverse_SingularReturnsFalseAndLeavesOutUntouched) {
        // Rank-deficient matrices of small integers (so det is exactly 0 in floats): zero, a flattening
        // scale, a repeated column, a column that is the sum of two others, a zero row.
        const float zero[16] = {};
        const float repeated[16] = {1, 2, 3, 4, 5, 6, 7, 8, 1, 2, 3, 4, 9, 1, 2, 3};
        const float summed[16] = {1, 2, 0, 1, 3, -1, 2, 0, 4, 1, 2, 1, 0, 0, 1, 5};
        const float zeroRow[16] = {1, 0, 3, 4, 5, 0, 7, 8, 9, 0, 2, 3, 4, 0, 6, 1};
        const Matrix4 singular[] = {
            Matrix4(zero),
            Matrix4::Scale(Vector3(1, 0, 1)),
            Matrix4(repeated),
            Matrix4(summed),
            Matrix4(zeroRow),
        };
        for (const Matrix4& m : singular) {
            Matrix4 out = Matrix4TestsHelpers::Sentinel();
            EXPECT_FALSE(m.Inverse(out));
            EXPECT_TRUE(Matrix4TestsHelpers::BitwiseEqual(out, Matrix4TestsHelpers::Sentinel()));
        }
    }

    TEST(Matrix4, Inverse_DeterminantBelowThresholdIsSingular) {
        // The contract's cut-off is |det| < 1e-30: a uniform scale of 1e-11 (det 1e-33) has no inverse,
        // one of 1e-9 (det 1e-27) does, and inverts to a scale of 1e9.
        Matrix4 out = Matrix4TestsHelpers::Sentinel();
        EXPECT_FALSE(Matrix4::Scale(Vector3(1e-11f, 1e-11f, 1e-11f)).Inverse(out));
        EXPECT_TRUE(Matrix4TestsHelpers::BitwiseEqual(out, Matrix4TestsHelpers::Sentinel()));
        ASSERT_TRUE(Matrix4::Scale(Vector3(1e-9f, 1e-9f, 1e-9f)).Inverse(out));
        EXPECT_TRUE(MatrixNearRel(out, Matrix4::Scale(Vector3(1e9f, 1e9f, 1e9f)), 1e-6f));
    }

    TEST(Matrix4, Inverse_NonFiniteReturnsFalseAndLeavesOutUntouched) {
        // A NaN or infinite element gives a non-finite determinant: no inverse, out unchanged.
        for (const float bad : {std::nanf(""), INFINITY}) {
            Matrix4 m;
            m(1, 2) = bad;
            m(2, 1) = 1.0f;
            Matrix4 out = Matrix4TestsHelpers::Sentinel();
            EXPECT_FALSE(m.Inverse(out));
            EXPECT_TRUE(Matrix4TestsHelpers::BitwiseEqual(out, Matrix4TestsHelpers::Sentinel()));
        }
    }

    TEST(Matrix4, Inverse_ConvenienceFormGivesIdentityWhenSingular) {
        // The value form falls back to identity for a singular matrix, and agrees with the bool form
        // otherwise.
        EXPECT_TRUE(MatrixNearRel(Matrix4::Scale(Vector3(0, 0, 0)).Inverse(), Matrix4(), 0.0f));
        const Matrix4 t = Matrix4::Translation(Vector3(1, 2, 3));
        EXPECT_TRUE(MatrixNearRel(t.Inverse(), Matrix4::Translation(Vector3(-1, -2, -3)), 0.0f));
    }

    TEST(Matrix4, MultiplyMatrix_MatchesGlm) {
        // a * b applies b first, as glm's a * b.
        std::mt19937 rng(21);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix4 a = RandomWellConditionedMatrix4(rng);
            const Matrix4 b = RandomWellConditionedMatrix4(rng);
            EXPECT_TRUE(MatrixNearRel(a * b, ToGlm(a) * ToGlm(b), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Matrix4, MultiplyVector4_MatchesGlm) {
        // M * v with v a column vector.
        std::mt19937 rng(22);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix4 m = RandomWellConditionedMatrix4(rng);
            const Vector4 v(RandomVector(rng, -10.0f, 10.0f), Uniform(rng, -2.0f, 2.0f));
            EXPECT_TRUE(VectorNearRel(m * v, ToGlm(m) * ToGlm(v), 1e-6f)) << "sample " << i;
        }
    }

    TEST(Matrix4, MultiplyPoint_DividesByW) {
        // A point through a projection comes back divided by its clip w, as glm's (P * (p, 1)) / w.
        std::mt19937 rng(23);
        const Matrix4 proj = Matrix4::Perspective(0.1f, 500.0f, 1.5f, 70.0f);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 p(Uniform(rng, -20.0f, 20.0f), Uniform(rng, -20.0f, 20.0f), Uniform(rng, -400.0f, -1.0f));
            const glm::vec4 clip = ToGlm(proj) * glm::vec4(ToGlm(p), 1.0f);
            EXPECT_TRUE(VectorNearRel(proj * p, glm::vec3(clip) / clip.w, 1e-5f)) << "sample " << i;
        }
    }

    TEST(Matrix4, TransformDirection_IgnoresTranslation) {
        // A direction through T R is only rotated; the same direction as a point also moves by T.
        const Matrix4 m = Matrix4::Translation(Vector3(10, 20, 30)) * Matrix4::Rotation(90.0f, Vector3(0, 1, 0));
        EXPECT_TRUE(VectorNearRel(m.TransformDirection(Vector3(1, 0, 0)), Vector3(0, 0, -1), 1e-6f));
        EXPECT_TRUE(VectorNearRel(m * Vector3(1, 0, 0), Vector3(10, 20, 29), 1e-6f));
    }

    TEST(Matrix4, FromMatrix3_FillsUpper3x3AndIdentityElsewhere) {
        // The 3x3 block is copied; the last row and column are (0, 0, 0, 1).
        const float e[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
        const Matrix4 m{Matrix3(e)};
        const float expected[16] = {1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0, 0, 0, 0, 1};
        EXPECT_TRUE(MatrixNearRel(m, Matrix4(expected), 0.0f));
    }
}  // namespace Matrix4Tests
