#pragma once
// Internal to the script library: the parser's state, ScriptLineParser.cpp (lines, commands,
// errors, ParseScript) and ScriptArguments.cpp (each command's arguments) implement it.
#include "ScriptLexer.h"
#include "ScriptParser.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace NCL::CSC8503::Detail {
    using Args = std::span<const ScriptToken>;

    // " (did you mean 'X'?)" for the candidate nearest `word`, or "" when none is near.
    std::string DidYouMean(std::string_view word, std::span<const std::string_view> candidates);

    // One parse of one script: ScriptParser.h's contract.
    class Parser {
    public:
        Parser(std::string_view fileName, const ScriptParseOptions& options)
            : fileName(fileName), windowWidth(options.defaultWindowWidth),
              windowHeight(options.defaultWindowHeight) {}

        ScriptParseResult Run(std::string_view text);

    private:
        void Error(int line, int column, std::string message);
        void ParseLine(std::string_view line);
        void ParseCommand(const std::vector<ScriptToken>& tokens);
        // The arguments of one command, one overload per alternative; false after an error.
        bool Parse(Commands::Window& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Camera& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Mouse& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Move& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Press& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Release& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Tap& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Hold& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Click& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Wheel& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Wait& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Screenshot& c, const ScriptToken& head, Args a);
        bool Parse(Commands::Pickmap& c, const ScriptToken& head, Args a);
        bool Parse(Commands::ExpectSelected& c, const ScriptToken& head, Args a);
        bool Parse(Commands::ExpectHit& c, const ScriptToken& head, Args a);
        bool Parse(Commands::ExpectDistance& c, const ScriptToken& head, Args a);
        bool Parse(Commands::ExpectSees& c, const ScriptToken& head, Args a);
        bool Parse(Commands::ExpectImage& c, const ScriptToken& head, Args a);
        bool Parse(Commands::ExpectPick& c, const ScriptToken& head, Args a);
        // NAME or none, the only argument of an `expect` form: `object` empty for none.
        bool ObjectName(const ScriptToken& head, Args a, std::string_view keyword, std::string& object);

        bool Count(const ScriptToken& head, Args args, std::size_t n, std::string_view label,
                   std::string_view usage);
        bool Float(const ScriptToken& t, std::string_view what, float& out);
        bool Integer(const ScriptToken& t, std::string_view what, std::int64_t lo, std::int64_t hi,
                     std::int64_t& out);
        bool Key(const ScriptToken& t, KeyboardKeys& out);
        bool Button(const ScriptToken& t, MouseButtons& out);
        bool Point(const ScriptToken& x, const ScriptToken& y, std::string_view what, Maths::Vector2& out);
        bool FrameCount(const ScriptToken& t, std::int64_t& out);
        bool OutputName(const ScriptToken& t, std::string_view what, std::string& out);
        bool AddFrames(const ScriptToken& head, std::int64_t frames);

        ScriptParseResult result;
        std::string fileName;
        int windowWidth;
        int windowHeight;
        int lineNo = 0;
        bool sawCommand = false;
        bool stopped = false;
        bool frameLimitReported = false;
        std::int64_t explicitFrames = 0;
        std::unordered_map<std::string, int> outputNameLines;
        std::vector<ScriptToken> tokens;
    };
}
