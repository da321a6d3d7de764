#pragma once
// Which instruction-set path the world query (GameWorld's RaycastClosest, RaycastAny, RaycastAll
// and the batch) runs, and how a batch walks incoherent rays. The paths give bit-identical
// answers; they differ only in how a node's eight child boxes are tested. Chosen once, at the
// first query, from the CPU (__builtin_cpu_supports), unless NCL_RAY_QUERY_PATH=baseline|avx2|avx512
// names another: one this build or this CPU lacks is refused with a line on stderr.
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
    // node each in turn (InterleavedQuery.inl); Auto (the default), interleaved when the main tree
    // and its shape records pass BatchInterleaveAutoBytes (an L3 cache's size). The same answers
    // bit for bit in every mode.
    enum class BatchInterleave : uint8_t { Auto, Always, Never };
    inline constexpr size_t BatchInterleaveAutoBytes = size_t{32} << 20;
    // Takes effect from the next batch; safe while other threads query.
    void SetBatchInterleave(BatchInterleave mode);
    BatchInterleave GetBatchInterleave();
}
