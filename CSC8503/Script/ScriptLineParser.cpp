// ParseScript (ScriptParser.h): a script read line by line into ScriptCommands, with its errors.
#include "ScriptParser.h"

#include "EditDistance.h"
#include "InputNames.h"
#include "ScriptLineParser.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <variant>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::CSC8503::Detail;

namespace {
    // The first word of every command ("window" ... "expect"), in ScriptCommandKeywords' order.
    const std::vector<std::string_view>& CommandHeads() {
        static const std::vector<std::string_view> heads = [] {
            std::vector<std::string_view> h;
            for (const std::string_view k : ScriptCommandKeywords) {
                const std::string_view head = k.substr(0, k.find(' '));
                if (h.empty() || h.back() != head) h.push_back(head);
            }
            return h;
        }();
        return heads;
    }

    // The second words of the `expect` forms ("selected" ... "pick"), in the same order.
    const std::vector<std::string_view>& ExpectForms() {
        static const std::vector<std::string_view> forms = [] {
            std::vector<std::string_view> f;
            for (const std::string_view k : ScriptCommandKeywords) {
                if (k.starts_with("expect ")) f.push_back(k.substr(7));
            }
            return f;
        }();
        return forms;
    }

    // A default-made command of the alternative whose keyword is `keyword`, or std::nullopt.
    template <std::size_t... I>
    std::optional<ScriptCommand> MakeCommand(std::string_view keyword, std::index_sequence<I...>) {
        std::optional<ScriptCommand> made;
        static_cast<void>(((ScriptCommandKeywords[I] == keyword ? (made.emplace(std::in_place_index<I>), true) : false) || ...));
        return made;
    }
}

std::string NCL::CSC8503::Detail::DidYouMean(std::string_view word, std::span<const std::string_view> candidates) {
    if (const auto near = ClosestName(word, candidates)) {
        return " (did you mean '" + std::string(*near) + "'?)";
    }
    return {};
}

namespace NCL::CSC8503::Detail {
    void Parser::Error(int line, int column, std::string message) {
        if (stopped) {
            return;
        }
        result.errors.push_back({fileName, line, column, std::move(message)});
        if (result.errors.size() >= ScriptLimits::MaxErrors) {
            result.errors.push_back({fileName, 0, 0,
                "too many errors; stopped after " + std::to_string(ScriptLimits::MaxErrors)});
            stopped = true;
        }
    }

    ScriptParseResult Parser::Run(std::string_view text) {
        result.script.fileName = fileName;
        if (text.size() > ScriptLimits::MaxScriptBytes) {
            Error(0, 0, "the script is " + std::to_string(text.size()) + " bytes; at most " +
                        std::to_string(ScriptLimits::MaxScriptBytes) + " bytes are allowed");
            return std::move(result);
        }
        if (text.starts_with("\xEF\xBB\xBF")) {
            text.remove_prefix(3);
        }
        result.script.source = std::string(text);
        // A NUL anywhere means a binary file: report where, and do not try to read the rest.
        if (const void* nul = std::memchr(text.data(), '\0', text.size())) {
            const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nul) - text.data());
            const std::string_view before = text.substr(0, at);
            int line = 1;
            std::size_t lineStart = 0;
            for (std::size_t i = 0; i < before.size(); ++i) {
                if (before[i] == '\n') {
                    ++line;
                    lineStart = i + 1;
                }
            }
            Error(line, static_cast<int>(at - lineStart) + 1,
                  "NUL byte; this looks like a binary file, not a script");
            return std::move(result);
        }

        std::size_t pos = 0;
        while (pos < text.size() && !stopped) {
            ++lineNo;
            const void* nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
            const std::size_t end = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text.data())
                                       : text.size();
            std::string_view line = text.substr(pos, end - pos);
            pos = nl ? end + 1 : text.size();
            if (!line.empty() && line.back() == '\r') {
                line.remove_suffix(1);
            }
            ParseLine(line);
        }

        if (result.errors.empty() && result.script.commands.empty()) {
            Error(0, 0, "the script has no commands");
        }
        result.script.windowWidth = windowWidth;
        result.script.windowHeight = windowHeight;
        if (!result.errors.empty()) {
            result.script.commands.clear();
        }
        return std::move(result);
    }

    void Parser::ParseLine(std::string_view line) {
        if (line.size() > ScriptLimits::MaxLineBytes) {
            Error(lineNo, 1, "line is " + std::to_string(line.size()) + " bytes long; a script line may be at most " +
                             std::to_string(ScriptLimits::MaxLineBytes) + " bytes");
            sawCommand = true;
            return;
        }
        for (std::size_t i = 0; i < line.size(); ++i) {
            const unsigned char c = static_cast<unsigned char>(line[i]);
            if ((c < 0x20 && c != '\t') || c == 0x7F) {
                char hex[8];
                std::snprintf(hex, sizeof(hex), "0x%02X", c);
                Error(lineNo, static_cast<int>(i) + 1, std::string("control character ") + hex +
                                                       "; a script is plain text");
                sawCommand = true;
                return;
            }
        }
        TokenizeLine(line, tokens);
        if (!tokens.empty()) {
            ParseCommand(tokens);
        }
    }

    void Parser::ParseCommand(const std::vector<ScriptToken>& line) {
        const ScriptToken& head = line.front();
        const bool first = !sawCommand;
        sawCommand = true;

        const std::vector<std::string_view>& heads = CommandHeads();
        const auto known = std::find_if(heads.begin(), heads.end(),
                                        [&](std::string_view h) { return EqualsIgnoreCase(h, head.text); });
        if (known == heads.end()) {
            Error(lineNo, head.column, "unknown command " + QuoteToken(head.text) + DidYouMean(head.text, heads));
            return;
        }
        if (result.script.commands.size() >= ScriptLimits::MaxCommands) {
            Error(lineNo, head.column, "the script has more than " + std::to_string(ScriptLimits::MaxCommands) +
                                       " commands");
            stopped = true;
            return;
        }

        Args args(line.data() + 1, line.size() - 1);
        std::string keyword(*known);
        if (keyword == "expect") {
            const std::vector<std::string_view>& forms = ExpectForms();
            if (args.empty()) {
                Error(lineNo, head.column, "'expect' needs what to check: selected, hit, distance, sees, image or pick");
                return;
            }
            const ScriptToken& form = args.front();
            const auto f = std::find_if(forms.begin(), forms.end(),
                                        [&](std::string_view name) { return EqualsIgnoreCase(name, form.text); });
            if (f == forms.end()) {
                Error(lineNo, form.column, "unknown expectation " + QuoteToken(form.text) + DidYouMean(form.text, forms));
                return;
            }
            keyword += " " + std::string(*f);
            args = args.subspan(1);
        }
        std::optional<ScriptCommand> c =
            MakeCommand(keyword, std::make_index_sequence<std::variant_size_v<ScriptCommand>>());
        if (!c) {
            Error(lineNo, head.column, "unknown command " + QuoteToken(head.text));
            return;
        }
        if (std::holds_alternative<Commands::Window>(*c) && !first) {
            Error(lineNo, head.column, "'window' must be the first command in the script");
            return;
        }
        const bool parsed = std::visit([&](auto& command) {
            command.line = lineNo;
            command.column = head.column;
            return Parse(command, head, args);
        }, *c);
        if (parsed) {
            result.script.commands.push_back(std::move(*c));
        }
    }
}

ScriptParseResult NCL::CSC8503::ParseScript(std::string_view text, std::string_view fileName,
                                            const ScriptParseOptions& options) {
    try {
        return Parser(fileName, options).Run(text);
    } catch (const std::bad_alloc&) {
        ScriptParseResult r;
        r.errors.push_back({std::string(fileName), 0, 0, "out of memory while reading the script"});
        return r;
    } catch (const std::exception& e) {
        ScriptParseResult r;
        r.errors.push_back({std::string(fileName), 0, 0, std::string("cannot parse script: ") + e.what()});
        return r;
    }
}
