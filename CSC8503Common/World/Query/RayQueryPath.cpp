#include "RayQueryPath.h"

#include "QueryPathTable.h"

#include <atomic>

using namespace NCL::CSC8503;

namespace {
    const WorldBVHDetail::QueryPathFunctions& FunctionsOf(RayQueryPath p) {
#if NCL_RAY_QUERY_X86_PATHS
        if (p == RayQueryPath::AVX512) {
            return WorldBVHDetail::AVX512Path;
        }
        if (p == RayQueryPath::AVX2) {
            return WorldBVHDetail::AVX2Path;
        }
#else
        (void)p;
#endif
        return WorldBVHDetail::BaselinePath;
    }
}

const WorldBVHDetail::QueryPathFunctions& WorldBVHDetail::ActiveQueryPath() {
    return FunctionsOf(ActiveRayQueryPath());
}

namespace {
    std::atomic<int> interleaveMode{static_cast<int>(BatchInterleave::Auto)};
}

void NCL::CSC8503::SetBatchInterleave(BatchInterleave mode) {
    interleaveMode.store(static_cast<int>(mode), std::memory_order_relaxed);
}

BatchInterleave NCL::CSC8503::GetBatchInterleave() {
    return static_cast<BatchInterleave>(interleaveMode.load(std::memory_order_relaxed));
}
