#pragma once
// The script's `expect` lines checked against the game after a frame.
#include "ScriptCommand.h"
#include "TutorialGame.h"

#include <string>

namespace NCL::CSC8503 {
    // True when the expectation holds. `why` says what was found, then what was expected, e.g.
    // "selected 'sphere-1-2', expected 'cube-0-4'" or "the last ray missed, expected hit 'floor'".
    bool CheckExpectation(const Commands::ExpectSelected& expect, const TutorialGame& game, std::string& why);
    bool CheckExpectation(const Commands::ExpectHit& expect, const TutorialGame& game, std::string& why);
    bool CheckExpectation(const Commands::ExpectDistance& expect, const TutorialGame& game, std::string& why);
    bool CheckExpectation(const Commands::ExpectSees& expect, const TutorialGame& game, std::string& why);
}
