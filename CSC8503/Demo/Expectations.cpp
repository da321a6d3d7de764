#include "Expectations.h"

#include <cmath>
#include <cstdio>

using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    std::string Quoted(const std::string& name) { return name.empty() ? "nothing" : "'" + name + "'"; }
}

bool NCL::CSC8503::CheckExpectation(const Commands::ExpectSelected& expect, const TutorialGame& game,
                                    std::string& why) {
    const GameObject* selected = game.GetSelectedObject();
    const std::string actual = selected ? selected->GetName() : "";
    why = "selected " + Quoted(actual) + ", expected " + Quoted(expect.object);
    return actual == expect.object;
}

bool NCL::CSC8503::CheckExpectation(const Commands::ExpectHit& expect, const TutorialGame& game, std::string& why) {
    const RayEvent* last = game.GetLastRayEvent();
    const std::string wanted = ", expected hit " + Quoted(expect.object);
    if (!last) {
        why = "no ray has been cast yet" + wanted;
        return false;
    }
    const std::string actual = last->hit ? last->objectName : "";
    why = (last->hit ? "the last ray hit " + Quoted(actual) : "the last ray missed") + wanted;
    return actual == expect.object;
}

bool NCL::CSC8503::CheckExpectation(const Commands::ExpectDistance& expect, const TutorialGame& game,
                                    std::string& why) {
    const RayEvent* last = game.GetLastRayEvent();
    char wanted[96];
    std::snprintf(wanted, sizeof wanted, ", expected distance %.6g +- %.6g", expect.distance, expect.tolerance);
    if (!last || !last->hit) {
        why = std::string(last ? "the last ray missed" : "no ray has been cast yet") + wanted;
        return false;
    }
    char text[96];
    std::snprintf(text, sizeof text, "the last ray hit at distance %.6g", last->collision.rayDistance);
    why = std::string(text) + wanted;
    return std::fabs(last->collision.rayDistance - expect.distance) <= expect.tolerance;
}

bool NCL::CSC8503::CheckExpectation(const Commands::ExpectSees& expect, const TutorialGame& game, std::string& why) {
    const GameObject* seen = game.GetSeenObject();
    const std::string actual = seen ? seen->GetName() : "";
    why = "the selection sees " + Quoted(actual) + ", expected " + Quoted(expect.object);
    return actual == expect.object;
}
