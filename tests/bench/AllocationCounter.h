#pragma once
// Heap accounting for the benchmark. This target replaces the global operator new and delete, so
// every C++ allocation made in the process (ours, Bullet's, Embree's std containers) is counted;
// Bullet's own allocator and Embree's memory monitor report into the same counters. Bytes are
// usable sizes as glibc reports them (malloc_usable_size), so allocator rounding is included.
#include <cstdint>

namespace RaycastBench {
    struct HeapCounters {
        std::int64_t liveBytes = 0;   // allocated and not yet freed
        std::int64_t peakBytes = 0;   // highest liveBytes since the last ResetPeak
        std::int64_t allocations = 0; // allocation calls since start
    };

    HeapCounters ReadHeap();
    // Starts a new peak window at the current live byte count.
    void ResetHeapPeak();
    // Adds a signed byte count reported by a library (Embree's memory monitor).
    void AddExternalBytes(std::int64_t bytes);

    // Plain malloc/free that count, for libraries that take allocator hooks (Bullet).
    void* CountingMalloc(std::size_t bytes);
    void CountingFree(void* p);

    // Live bytes added between construction and Bytes() (negative when more was freed).
    class HeapDelta {
    public:
        HeapDelta() : start(ReadHeap().liveBytes) {}
        std::int64_t Bytes() const { return ReadHeap().liveBytes - start; }

    private:
        std::int64_t start;
    };
}
