#include "ScriptOutputNames.h"

#include "ScriptCommand.h"

std::string NCL::CSC8503::CheckOutputName(std::string_view name, std::string_view extension) {
    if (name.size() > ScriptLimits::MaxNameBytes) {
        return "is longer than " + std::to_string(ScriptLimits::MaxNameBytes) + " bytes";
    }
    for (const char ch : name) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7F) {
            return "must not contain control characters";
        }
    }
    if (name.starts_with('/')) {
        return "must be relative to the output folder";
    }
    if (name.find('\\') != std::string_view::npos) {
        return "must not contain a backslash";
    }
    bool badComponent = false;
    std::size_t start = 0;
    while (true) {
        const std::size_t slash = name.find('/', start);
        const std::string_view part = name.substr(start, slash == std::string_view::npos ? std::string_view::npos
                                                                                         : slash - start);
        if (part == "..") {
            return "must not climb out of the output folder with '..'";
        }
        if (part.empty() || part == ".") {
            badComponent = true;
        }
        if (slash == std::string_view::npos) {
            break;
        }
        start = slash + 1;
    }
    if (badComponent) {
        return "must not contain empty or '.' path components";
    }
    if (!name.ends_with(extension)) {
        return "must end in " + std::string(extension);
    }
    const std::size_t lastSlash = name.rfind('/');
    const std::string_view file = lastSlash == std::string_view::npos ? name : name.substr(lastSlash + 1);
    if (file == extension) {
        return "needs a name before " + std::string(extension);
    }
    return {};
}
