// libFuzzer entry point for one target; NCL_FUZZ_TARGET names the function (FuzzTargets.h).
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return NCL::Fuzz::NCL_FUZZ_TARGET(data, size);
}
