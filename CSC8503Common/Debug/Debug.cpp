#include "Debug.h"

#include <algorithm>

using namespace NCL;
using namespace NCL::Maths;

std::vector<Debug::DebugLineEntry> Debug::lineEntries;
std::vector<Debug::DebugStringEntry> Debug::stringEntries;

void Debug::DrawLine(const Vector3& start, const Vector3& end, const Vector4& colour, float time) {
    lineEntries.push_back({start, end, colour, time});
}

void Debug::DrawAxisLines(const Matrix4& modelMatrix, float scale, float time) {
    const Vector3 origin = modelMatrix.GetPositionVector();
    DrawLine(origin, origin + modelMatrix.GetColumn(0).ToVector3().Normalised() * scale, RED, time);
    DrawLine(origin, origin + modelMatrix.GetColumn(1).ToVector3().Normalised() * scale, GREEN, time);
    DrawLine(origin, origin + modelMatrix.GetColumn(2).ToVector3().Normalised() * scale, BLUE, time);
}

void Debug::Print(const std::string& text, const Vector2& position, const Vector4& colour) {
    stringEntries.push_back({text, position, colour});
}

void Debug::UpdateRenderables(float dt) {
    for (DebugLineEntry& e : lineEntries) {
        e.time -= dt;
    }
    std::erase_if(lineEntries, [](const DebugLineEntry& e) { return !(e.time >= 0.0f); });
    stringEntries.clear();
}

void Debug::Clear() {
    lineEntries.clear();
    stringEntries.clear();
}
