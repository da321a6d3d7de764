#include "FuzzTargets.h"

#include <cstdio>
#include <cstdlib>

namespace {
    bool abortOnFailure = true;   // libFuzzer's driver never changes it; the replay test does
}

void NCL::Fuzz::SetAbortOnFailure(bool abort) {
    abortOnFailure = abort;
}

int NCL::Fuzz::Fail(const char* what) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    if (abortOnFailure) {
        std::abort();
    }
    return 1;
}
