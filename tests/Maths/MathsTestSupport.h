#pragma once
// Shared by the Maths tests: GLM conversions (GLM is the oracle), seeded random inputs, and
// comparisons whose tolerances say what they allow.
#include "Matrix3.h"
#include "Matrix4.h"
#include "Quaternion.h"
#include "Vector3.h"
#include "Vector4.h"
#include "Support/RandomScene.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace MathsTestSupport {
    using NCL::Maths::Matrix3;
    using NCL::Maths::Matrix4;
    using NCL::Maths::Quaternion;
    using NCL::Maths::Vector3;
    using NCL::Maths::Vector4;

    // Hundreds of samples per property; every generator is seeded so failures reproduce.
    constexpr int kSamples = 500;

    inline glm::vec3 ToGlm(const Vector3& v) { return {v.x, v.y, v.z}; }
    inline glm::vec4 ToGlm(const Vector4& v) { return {v.x, v.y, v.z, v.w}; }
    // Both libraries store matrices column-major, so the arrays copy straight across.
    inline glm::mat4 ToGlm(const Matrix4& m) { return glm::make_mat4(m.array); }
    inline glm::mat3 ToGlm(const Matrix3& m) { return glm::make_mat3(m.array); }
    // glm::quat's constructor takes w first.
    inline glm::quat ToGlm(const Quaternion& q) { return glm::quat(q.w, q.x, q.y, q.z); }

    inline Matrix4 FromGlm(const glm::mat4& m) {
        float e[16];
        std::copy_n(glm::value_ptr(m), 16, e);
        return Matrix4(e);
    }
    inline Matrix3 FromGlm(const glm::mat3& m) {
        float e[9];
        std::copy_n(glm::value_ptr(m), 9, e);
        return Matrix3(e);
    }

    using NCL::Maths::Uniform;
    using RandomScene::RandomVector;
    using RandomScene::RandomOrientation;
    using RandomScene::RandomUnitVector;

    // A dense matrix with entries in [-1, 1] plus 4 on the diagonal: diagonally dominant, so its
    // condition number is small (below ~5) and float inverses keep about six digits.
    inline Matrix4 RandomWellConditionedMatrix4(std::mt19937& rng) {
        Matrix4 m;
        for (int i = 0; i < 16; ++i) {
            m.array[i] = Uniform(rng, -1.0f, 1.0f) + (i % 5 == 0 ? 4.0f : 0.0f);
        }
        return m;
    }
    inline Matrix3 RandomWellConditionedMatrix3(std::mt19937& rng) {
        Matrix3 m;
        for (int i = 0; i < 9; ++i) {
            m.array[i] = Uniform(rng, -1.0f, 1.0f) + (i % 4 == 0 ? 3.0f : 0.0f);
        }
        return m;
    }

    // |actual - expected| <= rel * max(|expected|, 1): relative error for values of magnitude
    // above 1, absolute error `rel` below it (so results that should be 0 are not judged by a
    // relative measure they cannot meet).
    inline ::testing::AssertionResult NearRel(float actual, float expected, float rel) {
        const float allowed = rel * std::max(std::fabs(expected), 1.0f);
        if (std::fabs(actual - expected) <= allowed) {
            return ::testing::AssertionSuccess();
        }
        return ::testing::AssertionFailure() << actual << " vs expected " << expected << " (diff "
                                             << std::fabs(actual - expected) << ", allowed " << allowed << ")";
    }

    // Each element within rel * (largest |element| of `expected`, at least 1): a relative error
    // measured against the matrix's scale, so small elements formed by cancellation are judged
    // against the size of the whole matrix, not their own.
    template <int N>
    ::testing::AssertionResult ArraysNearRel(const float* actual, const float* expected, float rel) {
        float scale = 1.0f;
        for (int i = 0; i < N; ++i) {
            scale = std::max(scale, std::fabs(expected[i]));
        }
        const float allowed = rel * scale;
        for (int i = 0; i < N; ++i) {
            if (!(std::fabs(actual[i] - expected[i]) <= allowed)) {
                return ::testing::AssertionFailure() << "element " << i << " (column-major): " << actual[i]
                                                     << " vs expected " << expected[i] << ", allowed "
                                                     << allowed;
            }
        }
        return ::testing::AssertionSuccess();
    }
    inline ::testing::AssertionResult MatrixNearRel(const Matrix4& actual, const glm::mat4& expected, float rel) {
        return ArraysNearRel<16>(actual.array, glm::value_ptr(expected), rel);
    }
    inline ::testing::AssertionResult MatrixNearRel(const Matrix4& actual, const Matrix4& expected, float rel) {
        return ArraysNearRel<16>(actual.array, expected.array, rel);
    }
    inline ::testing::AssertionResult MatrixNearRel(const Matrix3& actual, const glm::mat3& expected, float rel) {
        return ArraysNearRel<9>(actual.array, glm::value_ptr(expected), rel);
    }
    inline ::testing::AssertionResult MatrixNearRel(const Matrix3& actual, const Matrix3& expected, float rel) {
        return ArraysNearRel<9>(actual.array, expected.array, rel);
    }
    inline ::testing::AssertionResult VectorNearRel(const Vector3& actual, const glm::vec3& expected, float rel) {
        return ArraysNearRel<3>(&actual.x, &expected.x, rel);
    }
    inline ::testing::AssertionResult VectorNearRel(const Vector3& actual, const Vector3& expected, float rel) {
        return ArraysNearRel<3>(&actual.x, &expected.x, rel);
    }
    inline ::testing::AssertionResult VectorNearRel(const Vector4& actual, const glm::vec4& expected, float rel) {
        return ArraysNearRel<4>(&actual.x, &expected.x, rel);
    }

    // q and -q are the same rotation. With b's sign matched to a, the chord |a - b| between unit
    // quaternions is 2 sin(angle / 4), where angle is that of the rotation a b*; it must not
    // exceed `maxAngleRadians`. (The chord keeps float precision for tiny angles; acos does not.)
    inline ::testing::AssertionResult SameRotation(const Quaternion& a, const Quaternion& b, float maxAngleRadians) {
        const Quaternion ua = a.Normalised();
        Quaternion ub = b.Normalised();
        if (Quaternion::Dot(ua, ub) < 0.0f) {
            ub = Quaternion(-ub.x, -ub.y, -ub.z, -ub.w);
        }
        const Quaternion d(ua.x - ub.x, ua.y - ub.y, ua.z - ub.z, ua.w - ub.w);
        const float angle = 4.0f * std::asin(std::min(d.Length() * 0.5f, 1.0f));
        if (angle <= maxAngleRadians) {
            return ::testing::AssertionSuccess();
        }
        return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w << ") and ("
                                             << b.x << ", " << b.y << ", " << b.z << ", " << b.w
                                             << ") differ by a rotation of " << angle << " rad";
    }
}
