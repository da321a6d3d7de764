#pragma once
// Which instruction-set path the world query (GameWorld's RaycastClosest, RaycastAny, RaycastAll
// and the batch) runs, and how a batch walks incoherent rays. The path is the one choice every
// query compiled per instruction set follows, made in Collision (RayQueryPathChoice.h:
// RayQueryPath, SetRayQueryPath, NCL_RAY_QUERY_PATH); QueryPathTable.h holds the world's
// functions for each.
#include "RayQueryPathChoice.h"

#include <cstddef>
#include <cstdint>

namespace NCL::CSC8503 {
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
