#include "ScriptCommand.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;

std::string_view NCL::CSC8503::ScriptCommandName(ScriptCommandType type) {
    switch (type) {
        case ScriptCommandType::Window:         return "window";
        case ScriptCommandType::Camera:         return "camera";
        case ScriptCommandType::Mouse:          return "mouse";
        case ScriptCommandType::Move:           return "move";
        case ScriptCommandType::Press:          return "press";
        case ScriptCommandType::Release:        return "release";
        case ScriptCommandType::Tap:            return "tap";
        case ScriptCommandType::Hold:           return "hold";
        case ScriptCommandType::Click:          return "click";
        case ScriptCommandType::Wheel:          return "wheel";
        case ScriptCommandType::Wait:           return "wait";
        case ScriptCommandType::Screenshot:     return "screenshot";
        case ScriptCommandType::Pickmap:        return "pickmap";
        case ScriptCommandType::ExpectSelected: return "expect selected";
        case ScriptCommandType::ExpectHit:      return "expect hit";
        case ScriptCommandType::ExpectDistance: return "expect distance";
        case ScriptCommandType::ExpectSees:     return "expect sees";
        case ScriptCommandType::ExpectImage:    return "expect image";
        case ScriptCommandType::ExpectPick:     return "expect pick";
    }
    return "?";
}

bool NCL::CSC8503::IsObserver(ScriptCommandType type) {
    switch (type) {
        case ScriptCommandType::Screenshot:
        case ScriptCommandType::Pickmap:
        case ScriptCommandType::ExpectSelected:
        case ScriptCommandType::ExpectHit:
        case ScriptCommandType::ExpectDistance:
        case ScriptCommandType::ExpectSees:
        case ScriptCommandType::ExpectImage:
        case ScriptCommandType::ExpectPick:
            return true;
        default:
            return false;
    }
}
