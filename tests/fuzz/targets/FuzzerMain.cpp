// libFuzzer entry point for one target; NCL_FUZZ_TARGET names the function (FuzzTargets.h).
// Fail() aborts under this driver; a target that returns non-zero some other way aborts here, as
// libFuzzer treats return values other than 0 and -1 as reserved rather than as a crash.
#include "FuzzTargets.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (NCL::Fuzz::NCL_FUZZ_TARGET(data, size) != 0) {
        std::abort();
    }
    return 0;
}
