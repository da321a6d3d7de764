// The project sampler (Sampler.h): values derived by hand from std::mt19937's standard-fixed
// output. (That they equal libstdc++'s distributions was checked once when the sampler replaced
// them; the demo's goldens and scripts, unchanged by the switch, would show any difference.)
#include "Sampler.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

namespace SamplerTests {
    using namespace NCL::Maths;

    // std::mt19937 with its default seed 5489 starts 3499211612, 581869302 (the standard fixes the
    // engine; [rand.predef] gives its 10000th output, 4123659995, checked here too).
    TEST(Sampler, EngineOutputIsTheStandardOne) {
        std::mt19937 rng;
        EXPECT_EQ(rng(), 3499211612u);
        EXPECT_EQ(rng(), 581869302u);
        rng.discard(9997);
        EXPECT_EQ(rng(), 4123659995u);
    }

    // 3499211612 lies in [2^31, 2^32), where floats are 256 apart: 3499211612 / 256 = 13668795.36,
    // so it rounds to 13668795 * 256 = 3499211520, and / 2^32 gives 13668795 / 2^24 =
    // 0.814723670482635498046875 exactly.
    // Uniform(-10, 10) of it is u * 20 - 10 in float: u * 20 = 273375900 / 2^24 needs 29 bits, and
    // rounded to float's 24 (floats in [16, 32) are 2^-19 apart: 8542996.875 * 2^-19) it becomes
    // 8542997 * 2^-19 = 16.294473648071289062; minus 10 is exact: 6.294473648071289062.
    TEST(Sampler, FloatFromTheFirstDrawDerivedByHand) {
        std::mt19937 rng;
        EXPECT_EQ(UniformFloat01(rng), 0.814723670482635498046875f);
        rng.seed(5489u);
        EXPECT_EQ(Uniform(rng, -10.0f, 10.0f), 6.294473648071289062f);
    }

    // A coin (UniformInt(0, 1)) is the top bit of the draw: (x * 2) >> 32. 3499211612 >= 2^31 gives 1,
    // 581869302 < 2^31 gives 0. UniformInt(0, 9) of 3499211612 is (3499211612 * 10) >> 32 = 8
    // (34992116120 / 4294967296 = 8.147).
    TEST(Sampler, IntegersDerivedByHand) {
        std::mt19937 rng;
        EXPECT_EQ(UniformInt(rng, 0, 1), 1);
        EXPECT_EQ(UniformInt(rng, 0, 1), 0);
        rng.seed(5489u);
        EXPECT_EQ(UniformInt(rng, 0, 9), 8);
        rng.seed(5489u);
        EXPECT_EQ(UniformInt(rng, 10, 19), 18);
    }

    // Always inside the interval, over many draws and awkward ranges.
    TEST(Sampler, StaysInRange) {
        std::mt19937 rng(99);
        for (int i = 0; i < 100000; ++i) {
            const float f = Uniform(rng, -1.0f, 1.0f);
            ASSERT_TRUE(f >= -1.0f && f < 1.0f) << f;
            const double d = UniformDouble01(rng);
            ASSERT_TRUE(d >= 0.0 && d < 1.0) << d;
            const int n = UniformInt(rng, -3, 7);
            ASSERT_TRUE(n >= -3 && n <= 7) << n;
        }
        EXPECT_EQ(UniformInt(rng, 5, 5), 5);
    }
}  // namespace SamplerTests
