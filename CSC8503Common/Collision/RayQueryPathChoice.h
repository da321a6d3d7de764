#pragma once
// Which instruction-set path the ray queries compiled more than once take: the world query
// (World/Query/RayQueryPath.h) and the triangle-mesh query (TriangleMeshPaths.h) follow the same
// choice. The paths give bit-identical answers; they differ only in how a node's eight child boxes
// are tested. Chosen once, at the first query, from the CPU (__builtin_cpu_supports), unless
// NCL_RAY_QUERY_PATH=baseline|avx2|avx512 names another: one this build or this CPU lacks is
// refused with a line on stderr.
#include <cstdint>

// Whether this build holds the AVX2 and AVX-512 paths (GCC or Clang on x86).
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define NCL_RAY_QUERY_X86_PATHS 1
#else
#define NCL_RAY_QUERY_X86_PATHS 0
#endif

namespace NCL::CSC8503 {
    enum class RayQueryPath : uint8_t { Baseline, AVX2, AVX512 };

    // "baseline" (SSE2 on x86-64), "avx2", "avx512".
    const char* RayQueryPathName(RayQueryPath p);
    // Compiled into this build and supported by this CPU.
    bool RayQueryPathAvailable(RayQueryPath p);
    // The path queries take now.
    RayQueryPath ActiveRayQueryPath();
    // Makes `p` the path every later query takes (tests, benchmarks); false, and nothing changes,
    // when it is not available. Safe while other threads query: each query reads the choice once.
    bool SetRayQueryPath(RayQueryPath p);
}
