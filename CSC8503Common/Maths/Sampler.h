#pragma once
// Every random draw of the project, on std::mt19937 (whose output the standard fixes) and never
// a std:: distribution (whose algorithm each library picks): libstdc++ 12's algorithms written
// out, so the numbers are the same on every standard library.
#include <cstdint>
#include <random>

namespace NCL::Maths {
    // A float in [0, 1): one 32-bit draw rounded to float, divided by 2^32, and pulled below 1
    // when the rounding reached it (libstdc++'s generate_canonical<float, 24>).
    inline float UniformFloat01(std::mt19937& rng) {
        const float r = static_cast<float>(rng()) / 4294967296.0f;
        return r < 1.0f ? r : 1.0f - 0x1p-24f;  // nextafter(1.0f, 0.0f)
    }

    // A double in [0, 1) from two draws, the first the low word (generate_canonical<double, 53>).
    inline double UniformDouble01(std::mt19937& rng) {
        const double lo = static_cast<double>(rng());
        const double hi = static_cast<double>(rng());
        const double r = (lo + hi * 4294967296.0) / 18446744073709551616.0;
        return r < 1.0 ? r : 1.0 - 0x1p-53;  // nextafter(1.0, 0.0)
    }

    // u * (hi - lo) + lo, u from UniformFloat01 (the standard uniform real distribution on [lo, hi)).
    inline float Uniform(std::mt19937& rng, float lo, float hi) { return UniformFloat01(rng) * (hi - lo) + lo; }
    inline double Uniform(std::mt19937& rng, double lo, double hi) { return UniformDouble01(rng) * (hi - lo) + lo; }

    // An integer in [0, range), range >= 1: Lemire's nearly divisionless method ("Fast Random
    // Integer Generation in an Interval", 2019), as libstdc++ draws from a 32-bit engine.
    inline uint32_t UniformBelow(std::mt19937& rng, uint32_t range) {
        uint64_t product = static_cast<uint64_t>(static_cast<uint32_t>(rng())) * range;
        uint32_t low = static_cast<uint32_t>(product);
        if (low < range) {
            const uint32_t threshold = (0u - range) % range;
            while (low < threshold) {
                product = static_cast<uint64_t>(static_cast<uint32_t>(rng())) * range;
                low = static_cast<uint32_t>(product);
            }
        }
        return static_cast<uint32_t>(product >> 32);
    }

    // An integer in [lo, hi], lo <= hi (the standard uniform int distribution on [lo, hi]).
    inline int UniformInt(std::mt19937& rng, int lo, int hi) {
        const uint32_t span = static_cast<uint32_t>(hi) - static_cast<uint32_t>(lo);
        const uint32_t offset = span == 0xFFFFFFFFu ? static_cast<uint32_t>(rng()) : UniformBelow(rng, span + 1u);
        return static_cast<int>(static_cast<uint32_t>(lo) + offset);
    }
}

namespace NCL::Maths {
    // Uniform(rng, lo, hi) as an object, where a generator keeps its ranges by name
    // (`FloatDistribution size(0.2f, 5.0f); ... size(rng)`).
    struct FloatDistribution {
        float lo, hi;
        FloatDistribution(float lo, float hi) : lo(lo), hi(hi) {}
        float operator()(std::mt19937& rng) const { return Uniform(rng, lo, hi); }
    };
    struct DoubleDistribution {
        double lo, hi;
        DoubleDistribution(double lo, double hi) : lo(lo), hi(hi) {}
        double operator()(std::mt19937& rng) const { return Uniform(rng, lo, hi); }
    };
}
