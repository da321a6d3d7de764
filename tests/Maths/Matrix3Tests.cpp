#include "MathsTestSupport.h"

#include "Matrix3.h"
#include "Matrix4.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

namespace Matrix3Tests {
    using namespace NCL::Maths;
    using namespace MathsTestSupport;

    namespace Matrix3TestsHelpers {
        // A matrix whose every element is a distinct value, to show an output was not written.
        Matrix3 Sentinel() {
            Matrix3 m;
            for (int i = 0; i < 9; ++i) {
                m.array[i] = 100.0f + static_cast<float>(i);
            }
            return m;
        }
        bool BitwiseEqual(const Matrix3& a, const Matrix3& b) {
            return std::memcmp(a.array, b.array, sizeof(a.array)) == 0;
        }
    }

    TEST(Matrix3, DefaultIsIdentity) {
        // 1s on the diagonal, 0s elsewhere.
        EXPECT_TRUE(MatrixNearRel(Matrix3(), glm::mat3(1.0f), 0.0f));
    }

    TEST(Matrix3, ElementAccess_IsColumnMajor) {
        // (row, column) reads array[column * 3 + row]; rows and columns agree with glm's.
        const float e[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
        const Matrix3 m(e);
        const glm::mat3 g = ToGlm(m);
        for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r) {
                EXPECT_EQ(m(r, c), static_cast<float>(c * 3 + r));
            }
            EXPECT_TRUE(VectorNearRel(m.GetColumn(c), g[c], 0.0f));
            EXPECT_TRUE(VectorNearRel(m.GetRow(c), glm::row(g, c), 0.0f));
        }
        Matrix3 s;
        s.SetColumn(1, Vector3(7, 8, 9));
        EXPECT_EQ(s.GetColumn(1), Vector3(7, 8, 9));
        EXPECT_EQ(s.GetColumn(0), Vector3(1, 0, 0));
        EXPECT_EQ(s.GetColumn(2), Vector3(0, 0, 1));
    }

    TEST(Matrix3, FromMatrix4_TakesUpper3x3) {
        // The translation column and last row of a 4x4 are dropped.
        float e[16];
        for (int i = 0; i < 16; ++i) {
            e[i] = static_cast<float>(i);
        }
        const float expected[9] = {0, 1, 2, 4, 5, 6, 8, 9, 10};
        EXPECT_TRUE(MatrixNearRel(Matrix3(Matrix4(e)), Matrix3(expected), 0.0f));
    }

    TEST(Matrix3, Rotation_MatchesGlmRotate) {
        // Random axes of any length, angles in [-720, 720] degrees, against the upper 3x3 of
        // glm::rotate; 2e-6 allows a few float roundings of sin and cos.
        std::mt19937 rng(31);
        for (int i = 0; i < kSamples; ++i) {
            const Vector3 axis = RandomUnitVector(rng) * Uniform(rng, 0.01f, 50.0f);
            const float degrees = Uniform(rng, -720.0f, 720.0f);
            const glm::mat3 expected(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), ToGlm(axis)));
            EXPECT_TRUE(MatrixNearRel(Matrix3::Rotation(degrees, axis), expected, 2e-6f)) << "sample " << i;
        }
    }

    TEST(Matrix3, Rotation_ZeroAxisGivesIdentity) {
        // No axis, no rotation.
        EXPECT_TRUE(MatrixNearRel(Matrix3::Rotation(30.0f, Vector3(0, 0, 0)), Matrix3(), 0.0f));
    }

    TEST(Matrix3, Scale_IsDiagonal) {
        // diag(2, -3, 0.5) scales each axis on its own.
        const Matrix3 s = Matrix3::Scale(Vector3(2, -3, 0.5f));
        EXPECT_EQ(s * Vector3(1, 1, 1), Vector3(2, -3, 0.5f));
        EXPECT_TRUE(MatrixNearRel(s, glm::mat3(glm::scale(glm::mat4(1.0f), glm::vec3(2, -3, 0.5f))), 0.0f));
    }

    TEST(Matrix3, Transposed_MatchesGlm) {
        // Rows become columns.
        std::mt19937 rng(32);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix3 m = RandomWellConditionedMatrix3(rng);
            EXPECT_TRUE(MatrixNearRel(m.Transposed(), glm::transpose(ToGlm(m)), 0.0f)) << "sample " << i;
        }
    }

    TEST(Matrix3, Determinant_MatchesGlm) {
        // det of random dense matrices (|det| up to ~64), relative 1e-5.
        std::mt19937 rng(33);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix3 m = RandomWellConditionedMatrix3(rng);
            EXPECT_TRUE(NearRel(m.Determinant(), glm::determinant(ToGlm(m)), 1e-5f)) << "sample " << i;
        }
    }

    TEST(Matrix3, Inverse_MatchesGlmInverse) {
        // Diagonally dominant random matrices against glm::inverse, 1e-5 of the largest element.
        std::mt19937 rng(34);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix3 m = RandomWellConditionedMatrix3(rng);
            Matrix3 inv;
            ASSERT_TRUE(m.Inverse(inv)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(inv, glm::inverse(ToGlm(m)), 1e-5f)) << "sample " << i;
            EXPECT_TRUE(MatrixNearRel(m * inv, Matrix3(), 1e-5f)) << "sample " << i;
        }
    }

    TEST(Matrix3, Inverse_OfRotationIsTranspose) {
        // R^-1 = R^T for a rotation.
        std::mt19937 rng(35);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix3 r = Matrix3::Rotation(Uniform(rng, -180.0f, 180.0f), RandomUnitVector(rng));
            Matrix3 inv;
            ASSERT_TRUE(r.Inverse(inv));
            EXPECT_TRUE(MatrixNearRel(inv, r.Transposed(), 2e-6f)) << "sample " << i;
        }
    }

    TEST(Matrix3, Inverse_SingularReturnsFalseAndLeavesOutUntouched) {
        // Rank-deficient integer matrices (det exactly 0): zero, a flattening scale, a repeated
        // column, a column that is the sum of the other two, and a NaN element.
        const float zero[9] = {};
        const float repeated[9] = {1, 2, 3, 4, 5, 6, 1, 2, 3};
        const float summed[9] = {1, 2, 3, -1, 4, 0, 0, 6, 3};
        float withNaN[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        withNaN[4] = std::nanf("");
        const Matrix3 singular[] = {Matrix3(zero), Matrix3::Scale(Vector3(2, 3, 0)), Matrix3(repeated), Matrix3(summed),
                                    Matrix3(withNaN)};
        for (const Matrix3& m : singular) {
            Matrix3 out = Matrix3TestsHelpers::Sentinel();
            EXPECT_FALSE(m.Inverse(out));
            EXPECT_TRUE(Matrix3TestsHelpers::BitwiseEqual(out, Matrix3TestsHelpers::Sentinel()));
        }
    }

    TEST(Matrix3, Inverse_DeterminantBelowThresholdIsSingular) {
        // The contract's cut-off is |det| < 1e-30: a uniform scale of 1e-11 (det 1e-33) has no inverse,
        // one of 1e-9 (det 1e-27) does.
        Matrix3 out = Matrix3TestsHelpers::Sentinel();
        EXPECT_FALSE(Matrix3::Scale(Vector3(1e-11f, 1e-11f, 1e-11f)).Inverse(out));
        EXPECT_TRUE(Matrix3TestsHelpers::BitwiseEqual(out, Matrix3TestsHelpers::Sentinel()));
        ASSERT_TRUE(Matrix3::Scale(Vector3(1e-9f, 1e-9f, 1e-9f)).Inverse(out));
        EXPECT_TRUE(MatrixNearRel(out, Matrix3::Scale(Vector3(1e9f, 1e9f, 1e9f)), 1e-6f));
    }

    TEST(Matrix3, Multiply_MatchesGlm) {
        // a * b applies b first; M * v with v a column vector.
        std::mt19937 rng(36);
        for (int i = 0; i < kSamples; ++i) {
            const Matrix3 a = RandomWellConditionedMatrix3(rng);
            const Matrix3 b = RandomWellConditionedMatrix3(rng);
            const Vector3 v = RandomVector(rng, -10.0f, 10.0f);
            EXPECT_TRUE(MatrixNearRel(a * b, ToGlm(a) * ToGlm(b), 1e-6f)) << "sample " << i;
            EXPECT_TRUE(VectorNearRel(a * v, ToGlm(a) * ToGlm(v), 1e-6f)) << "sample " << i;
        }
    }
}  // namespace Matrix3Tests
