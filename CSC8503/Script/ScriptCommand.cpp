#include "ScriptCommand.h"

#include <type_traits>

using namespace NCL::CSC8503;

std::string_view NCL::CSC8503::ScriptCommandName(const ScriptCommand& c) {
    return std::visit([](const auto& command) { return command.keyword; }, c);
}

const CommandPlace& NCL::CSC8503::PlaceOf(const ScriptCommand& c) {
    return std::visit([](const auto& command) -> const CommandPlace& { return command; }, c);
}

bool NCL::CSC8503::IsObserver(const ScriptCommand& c) {
    return std::visit([](const auto& command) {
        return std::is_base_of_v<Observation, std::decay_t<decltype(command)>>;
    }, c);
}
