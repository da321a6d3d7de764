#include "EmbreeSupport.h"

#include "AllocationCounter.h"

#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace RaycastBench {
    namespace {
        bool MemoryMonitor(void*, ssize_t bytes, bool post) {
            if (!post) {
                AddExternalBytes(static_cast<std::int64_t>(bytes));
            }
            return true;
        }

        void ErrorHandler(void*, RTCError code, const char* message) {
            std::fprintf(stderr, "embree error %d: %s\n", static_cast<int>(code), message ? message : "");
        }
    }

    RTCDevice NewBenchDevice() {
        RTCDevice device = rtcNewDevice("threads=1");
        if (!device) {
            throw std::runtime_error("rtcNewDevice failed");
        }
        rtcSetDeviceErrorFunction(device, ErrorHandler, nullptr);
        rtcSetDeviceMemoryMonitorFunction(device, MemoryMonitor, nullptr);
        return device;
    }
}
