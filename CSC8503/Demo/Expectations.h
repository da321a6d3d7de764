#pragma once
// The script's `expect` lines checked against the game after a frame.
#include "ScriptCommand.h"
#include "TutorialGame.h"

#include <string>

namespace NCL::CSC8503 {
    // True when the expectation holds. On false, `why` says what was found instead, e.g.
    // "selected 'sphere-1-2'" or "the last ray missed"; on true, what was checked.
    bool CheckExpectation(const ScriptCommand& expect, const TutorialGame& game, std::string& why);
}
