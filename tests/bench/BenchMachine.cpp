#include "BenchMachine.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>

#ifndef RAYCAST_BENCH_CXX_FLAGS
#define RAYCAST_BENCH_CXX_FLAGS "unknown (not given by CMakeLists.txt)"
#endif
#ifndef RAYCAST_BENCH_BUILD_TYPE
#define RAYCAST_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef RAYCAST_BENCH_COMPILER
#define RAYCAST_BENCH_COMPILER "unknown compiler"
#endif

namespace RaycastBench {
    std::string LoadAverage() {
        std::ifstream f("/proc/loadavg");
        std::string one;
        f >> one;
        return one.empty() ? "unknown" : one;
    }

    std::string CpuName() {
        std::ifstream f("/proc/cpuinfo");
        for (std::string line; std::getline(f, line);) {
            if (line.rfind("model name", 0) == 0) {
                const auto p = line.find(':');
                return p == std::string::npos ? line : line.substr(p + 2);
            }
        }
        return "unknown CPU";
    }

    std::string CpuIsa() {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_cpu_init();
        auto yes = [](bool b) { return b ? std::string(" yes") : std::string(" no"); };
        return "sse4.2" + yes(__builtin_cpu_supports("sse4.2")) + ", avx" + yes(__builtin_cpu_supports("avx")) +
               ", avx2" + yes(__builtin_cpu_supports("avx2")) + ", fma" + yes(__builtin_cpu_supports("fma")) +
               ", avx512f" + yes(__builtin_cpu_supports("avx512f"));
#else
        return "not an x86 CPU";
#endif
    }

    std::string CompileFlags() {
        const std::string flags = RAYCAST_BENCH_CXX_FLAGS;
        return std::string(RAYCAST_BENCH_COMPILER) + ", build type " + RAYCAST_BENCH_BUILD_TYPE + ", flags `" +
               (flags.empty() ? std::string("(none)") : flags) + "`";
    }

    double ProcessCpuSeconds() {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }

    double CpuClockOverheadSeconds() {
        static const double overhead = [] {
            double least = 1.0;
            for (int i = 0; i < 2000; ++i) {
                const double a = ProcessCpuSeconds();
                const double b = ProcessCpuSeconds();
                least = std::min(least, b - a);
            }
            return std::max(0.0, least);
        }();
        return overhead;
    }

    double WallSeconds() {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }
}
