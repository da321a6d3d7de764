#pragma once
// What raycast-bench says about the machine and the build it runs on, and its clocks.
#include <string>

namespace RaycastBench {
    // The 1-minute load average: other work on the machine skews every figure.
    std::string LoadAverage();
    // The first "model name" of /proc/cpuinfo.
    std::string CpuName();
    // The instruction sets this CPU has, by __builtin_cpu_supports: "sse4.2 yes, avx yes, ...".
    std::string CpuIsa();
    // The compiler, build type and flags this benchmark was compiled with (CMAKE_CXX_FLAGS and
    // the build type's flags, given by CMakeLists.txt as compile definitions).
    std::string CompileFlags();
    // CPU time of the whole process (every thread), in seconds: CLOCK_PROCESS_CPUTIME_ID.
    double ProcessCpuSeconds();
    // What one ProcessCpuSeconds() call adds to a CPU interval (it is a system call, not vDSO):
    // the least of many back-to-back pairs, measured once. Taken off each timed pass, so that a
    // pass over a handful of rays (those starting inside an object) is not mostly clock reads.
    double CpuClockOverheadSeconds();
    // Wall-clock time, in seconds, from an arbitrary start: CLOCK_MONOTONIC via steady_clock.
    double WallSeconds();
}
