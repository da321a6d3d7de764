#include "RayQueryPathChoice.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace NCL::CSC8503;

namespace {
    bool CpuHas(RayQueryPath p) {
        switch (p) {
            case RayQueryPath::Baseline:
                return true;
#if NCL_RAY_QUERY_X86_PATHS
            case RayQueryPath::AVX2:
                return __builtin_cpu_supports("avx2");
            case RayQueryPath::AVX512:
                return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f") &&
                       __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
                       __builtin_cpu_supports("avx512dq");
#else
            default:
                return false;
#endif
        }
        return false;
    }

    RayQueryPath BestAvailable() {
        for (RayQueryPath p : {RayQueryPath::AVX512, RayQueryPath::AVX2}) {
            if (RayQueryPathAvailable(p)) {
                return p;
            }
        }
        return RayQueryPath::Baseline;
    }

    // The first choice: NCL_RAY_QUERY_PATH when it names an available path, else the best.
    RayQueryPath InitialChoice() {
        const char* asked = std::getenv("NCL_RAY_QUERY_PATH");
        if (asked && *asked) {
            for (RayQueryPath p : {RayQueryPath::Baseline, RayQueryPath::AVX2, RayQueryPath::AVX512}) {
                if (std::strcmp(asked, RayQueryPathName(p)) == 0) {
                    if (RayQueryPathAvailable(p)) {
                        return p;
                    }
                    std::fprintf(stderr, "NCL_RAY_QUERY_PATH=%s: not available on this CPU or in this build; using %s\n",
                                 asked, RayQueryPathName(BestAvailable()));
                    return BestAvailable();
                }
            }
            std::fprintf(stderr, "NCL_RAY_QUERY_PATH=%s: unknown (baseline, avx2 or avx512); using %s\n", asked,
                         RayQueryPathName(BestAvailable()));
        }
        return BestAvailable();
    }

    std::atomic<int>& Chosen() {
        static std::atomic<int> chosen{static_cast<int>(InitialChoice())};
        return chosen;
    }
}

const char* NCL::CSC8503::RayQueryPathName(RayQueryPath p) {
    switch (p) {
        case RayQueryPath::Baseline: return "baseline";
        case RayQueryPath::AVX2: return "avx2";
        case RayQueryPath::AVX512: return "avx512";
    }
    return "?";
}

bool NCL::CSC8503::RayQueryPathAvailable(RayQueryPath p) {
    return (p == RayQueryPath::Baseline || NCL_RAY_QUERY_X86_PATHS) && CpuHas(p);
}

RayQueryPath NCL::CSC8503::ActiveRayQueryPath() {
    return static_cast<RayQueryPath>(Chosen().load(std::memory_order_relaxed));
}

bool NCL::CSC8503::SetRayQueryPath(RayQueryPath p) {
    if (!RayQueryPathAvailable(p)) {
        return false;
    }
    Chosen().store(static_cast<int>(p), std::memory_order_relaxed);
    return true;
}
