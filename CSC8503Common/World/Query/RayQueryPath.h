#pragma once
// The world query (GameWorld's RaycastClosest, RaycastAny, RaycastAll and the batch, through
// WorldBVH) is compiled for several x86 instruction sets, and one is chosen once, at the first
// query, from what the CPU supports (__builtin_cpu_supports): AVX-512 (F, VL, BW, DQ), else AVX2,
// else the baseline (SSE2 on x86-64, plain C++ elsewhere). The paths differ only in how a ray is
// tested against a node's eight child boxes (two 4-lane SSE tests, one 8-lane AVX2 test, one
// AVX-512 test into a mask register); the shape tests and the tie rule are the same code, so every
// path gives bit-identical answers (tests/World/RayQueryPathTests.cpp runs each on the same rays).
//
// NCL_RAY_QUERY_PATH=baseline|avx2|avx512 in the environment picks a path instead; one this build
// or this CPU lacks is refused with a line on stderr and the choice falls back to the CPU's best.
#include <cstddef>
#include <cstdint>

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

    // How RaycastClosestBatch (and RaycastPixels) answers a run of 16 rays that is not coherent
    // enough for one packet: Never, one ray after the other; Always, their walks interleaved, one
    // node each in turn, so that one ray's loads arrive while the others work
    // (WorldBVHInterleave.inl); Auto (the default), interleaved when the main tree and its shape
    // records pass BatchInterleaveAutoBytes. Answers are the same bit for bit in every mode. On
    // this project's machine interleaving measured 0.9x at 100k objects (10 MB, within the
    // last-level cache) and about 1.4x at 1M (105 MB); the threshold is the 32 MiB L3 of one
    // chiplet of such a CPU (the system's own figure was not reliable there).
    enum class BatchInterleave : uint8_t { Auto, Always, Never };
    inline constexpr size_t BatchInterleaveAutoBytes = size_t{32} << 20;
    void SetBatchInterleave(BatchInterleave mode);  // safe while other threads query
    BatchInterleave GetBatchInterleave();
}
