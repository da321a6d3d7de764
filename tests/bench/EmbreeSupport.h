#pragma once
// What the benchmark's three Embree engines (EmbreeEngine.cpp, EmbreeUserEngine.cpp,
// EmbreeMeshEngine.cpp) share: their device, and the order in which rays go into packets.
#include <embree3/rtcore.h>

#include "PacketOrder.h"

namespace RaycastBench {
    // A device with threads=1 (a single-threaded build, as every engine gets), Embree's errors
    // printed to stderr, its allocations counted by AllocationCounter (each once, on the call
    // before it). Throws std::runtime_error when Embree cannot make one.
    RTCDevice NewBenchDevice();
}
