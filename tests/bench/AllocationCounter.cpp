#include "AllocationCounter.h"

#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>

namespace {
    std::atomic<std::int64_t> liveBytes{0};
    std::atomic<std::int64_t> peakBytes{0};
    std::atomic<std::int64_t> allocationCount{0};

    void NotePeak(std::int64_t live) {
        std::int64_t peak = peakBytes.load(std::memory_order_relaxed);
        while (live > peak && !peakBytes.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
        }
    }

    void* Counted(void* p) {
        if (p) {
            const auto bytes = static_cast<std::int64_t>(malloc_usable_size(p));
            NotePeak(liveBytes.fetch_add(bytes, std::memory_order_relaxed) + bytes);
            allocationCount.fetch_add(1, std::memory_order_relaxed);
        }
        return p;
    }

    void Release(void* p) {
        if (p) {
            liveBytes.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
            std::free(p);
        }
    }

    void* Allocate(std::size_t bytes) {
        void* p = Counted(std::malloc(bytes ? bytes : 1));
        if (!p) {
            throw std::bad_alloc();
        }
        return p;
    }

    void* AllocateAligned(std::size_t bytes, std::align_val_t align) {
        const auto a = static_cast<std::size_t>(align) < sizeof(void*) ? sizeof(void*) : static_cast<std::size_t>(align);
        void* p = nullptr;
        if (posix_memalign(&p, a, bytes ? bytes : 1) != 0) {
            throw std::bad_alloc();
        }
        return Counted(p);
    }
}

namespace RaycastBench {
    HeapCounters ReadHeap() {
        return {liveBytes.load(std::memory_order_relaxed), peakBytes.load(std::memory_order_relaxed),
                allocationCount.load(std::memory_order_relaxed)};
    }

    void ResetHeapPeak() {
        peakBytes.store(liveBytes.load(std::memory_order_relaxed), std::memory_order_relaxed);
    }

    void AddExternalBytes(std::int64_t bytes) {
        NotePeak(liveBytes.fetch_add(bytes, std::memory_order_relaxed) + bytes);
    }

    void* CountingMalloc(std::size_t bytes) { return Counted(std::malloc(bytes ? bytes : 1)); }
    void CountingFree(void* p) { Release(p); }
}

// ---- Replacements of the global allocation functions ([new.delete]) --------------------------

void* operator new(std::size_t n) { return Allocate(n); }
void* operator new[](std::size_t n) { return Allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return Counted(std::malloc(n ? n : 1)); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return Counted(std::malloc(n ? n : 1)); }
void* operator new(std::size_t n, std::align_val_t a) { return AllocateAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return AllocateAligned(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try { return AllocateAligned(n, a); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try { return AllocateAligned(n, a); } catch (...) { return nullptr; }
}

void operator delete(void* p) noexcept { Release(p); }
void operator delete[](void* p) noexcept { Release(p); }
void operator delete(void* p, std::size_t) noexcept { Release(p); }
void operator delete[](void* p, std::size_t) noexcept { Release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { Release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { Release(p); }
void operator delete(void* p, std::align_val_t) noexcept { Release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { Release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { Release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { Release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { Release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { Release(p); }
