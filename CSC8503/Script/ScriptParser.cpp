#include "ScriptParser.h"

#include "EditDistance.h"
#include "InputNames.h"
#include "ScriptLexer.h"
#include "ScriptOutputNames.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <algorithm>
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

namespace {
    using Args = std::span<const ScriptToken>;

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
        ((ScriptCommandKeywords[I] == keyword ? (made.emplace(std::in_place_index<I>), true) : false) || ...);
        return made;
    }

    std::string DidYouMean(std::string_view word, std::span<const std::string_view> candidates) {
        if (const auto near = ClosestName(word, candidates)) {
            return " (did you mean '" + std::string(*near) + "'?)";
        }
        return {};
    }

    std::string FormatNumber(double v) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%g", v);
        return buf;
    }

    std::string Plural(std::size_t n, std::string_view word) {
        return std::to_string(n) + " " + std::string(word) + (n == 1 ? "" : "s");
    }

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

    bool Parser::Parse(Commands::Window& c, const ScriptToken& head, Args a) {
        std::int64_t w = 0, h = 0;
        if (!Count(head, a, 2, "window", "W H") ||
            !Integer(a[0], "window width", 1, ScriptLimits::MaxWindowSide, w) ||
            !Integer(a[1], "window height", 1, ScriptLimits::MaxWindowSide, h)) {
            return false;
        }
        c.width = static_cast<int>(w);
        c.height = static_cast<int>(h);
        windowWidth = c.width;
        windowHeight = c.height;
        result.script.windowFromScript = true;
        return true;
    }

    bool Parser::Parse(Commands::Camera& c, const ScriptToken& head, Args a) {
        if (!Count(head, a, 5, "camera", "X Y Z PITCH YAW") ||
            !Float(a[0], "camera x", c.position.x) || !Float(a[1], "camera y", c.position.y) ||
            !Float(a[2], "camera z", c.position.z) || !Float(a[3], "camera pitch", c.pitch) ||
            !Float(a[4], "camera yaw", c.yaw)) {
            return false;
        }
        if (c.pitch < -ScriptLimits::MaxPitch || c.pitch > ScriptLimits::MaxPitch) {
            Error(lineNo, a[3].column, "camera pitch " + QuoteToken(a[3].text) + " is out of range (-90 to 90)");
            return false;
        }
        return true;
    }

    bool Parser::Parse(Commands::Mouse& c, const ScriptToken& head, Args a) {
        return Count(head, a, 2, "mouse", "X Y") && Point(a[0], a[1], "mouse", c.pixel);
    }

    bool Parser::Parse(Commands::Move& c, const ScriptToken& head, Args a) {
        return Count(head, a, 2, "move", "DX DY") && Float(a[0], "move dx", c.motion.x) &&
               Float(a[1], "move dy", c.motion.y) && AddFrames(head, 1);
    }

    bool Parser::Parse(Commands::Press& c, const ScriptToken& head, Args a) {
        return Count(head, a, 1, "press", "KEY") && Key(a[0], c.key);
    }

    bool Parser::Parse(Commands::Release& c, const ScriptToken& head, Args a) {
        return Count(head, a, 1, "release", "KEY") && Key(a[0], c.key);
    }

    bool Parser::Parse(Commands::Tap& c, const ScriptToken& head, Args a) {
        return Count(head, a, 1, "tap", "KEY") && Key(a[0], c.key) && AddFrames(head, 1);
    }

    bool Parser::Parse(Commands::Hold& c, const ScriptToken& head, Args a) {
        return Count(head, a, 2, "hold", "KEY FRAMES") && Key(a[0], c.key) && FrameCount(a[1], c.frames) &&
               AddFrames(head, c.frames);
    }

    bool Parser::Parse(Commands::Click& c, const ScriptToken& head, Args a) {
        if (a.size() != 1 && a.size() != 3) {
            const int column = a.size() > 3 ? a[3].column : (a.size() == 2 ? a[1].column : head.column);
            Error(lineNo, column, "'click' takes 1 or 3 arguments (BUTTON [X Y]), got " + std::to_string(a.size()));
            return false;
        }
        if (!Button(a[0], c.button)) {
            return false;
        }
        if (a.size() == 3) {
            Maths::Vector2 pixel;
            if (!Point(a[1], a[2], "click", pixel)) {
                return false;
            }
            c.pixel = pixel;
        }
        return AddFrames(head, 1);
    }

    bool Parser::Parse(Commands::Wheel& c, const ScriptToken& head, Args a) {
        std::int64_t n = 0;
        if (!Count(head, a, 1, "wheel", "N") ||
            !Integer(a[0], "wheel notches", -ScriptLimits::MaxWheel, ScriptLimits::MaxWheel, n)) {
            return false;
        }
        if (n == 0) {
            Error(lineNo, a[0].column, "wheel notches must not be 0");
            return false;
        }
        c.notches = static_cast<int>(n);
        return AddFrames(head, 1);
    }

    bool Parser::Parse(Commands::Wait& c, const ScriptToken& head, Args a) {
        return Count(head, a, 1, "wait", "FRAMES") && FrameCount(a[0], c.frames) && AddFrames(head, c.frames);
    }

    bool Parser::Parse(Commands::Screenshot& c, const ScriptToken& head, Args a) {
        return Count(head, a, 1, "screenshot", "NAME.png") && OutputName(a[0], "screenshot", c.file);
    }

    bool Parser::Parse(Commands::Pickmap& c, const ScriptToken& head, Args a) {
        return Count(head, a, 1, "pickmap", "NAME.png") && OutputName(a[0], "pickmap", c.file);
    }

    bool Parser::ObjectName(const ScriptToken& head, Args a, std::string_view keyword, std::string& object) {
        if (!Count(head, a, 1, keyword, "NAME or none")) {
            return false;
        }
        object = EqualsIgnoreCase(a[0].text, "none") ? std::string() : std::string(a[0].text);
        return true;
    }

    bool Parser::Parse(Commands::ExpectSelected& c, const ScriptToken& head, Args a) {
        return ObjectName(head, a, c.keyword, c.object);
    }

    bool Parser::Parse(Commands::ExpectHit& c, const ScriptToken& head, Args a) {
        return ObjectName(head, a, c.keyword, c.object);
    }

    bool Parser::Parse(Commands::ExpectSees& c, const ScriptToken& head, Args a) {
        return ObjectName(head, a, c.keyword, c.object);
    }

    bool Parser::Parse(Commands::ExpectPick& c, const ScriptToken& head, Args a) {
        std::int64_t x = 0, y = 0;   // a pixel of the window
        if (!Count(head, a, 3, c.keyword, "X Y NAME or none") || !Integer(a[0], "pick x", 0, windowWidth - 1, x) ||
            !Integer(a[1], "pick y", 0, windowHeight - 1, y)) {
            return false;
        }
        c.x = static_cast<int>(x);
        c.y = static_cast<int>(y);
        c.object = EqualsIgnoreCase(a[2].text, "none") ? std::string() : std::string(a[2].text);
        return true;
    }

    bool Parser::Parse(Commands::ExpectImage& c, const ScriptToken& head, Args a) {
        if (a.empty() || a.size() > 2) {
            return Count(head, a, 1, "expect image", "GOLDEN.png [TOLERANCE]");
        }
        c.golden = std::string(a[0].text);
        if (c.golden.size() < 5 || c.golden.compare(c.golden.size() - 4, 4, ".png") != 0) {
            Error(lineNo, a[0].column, "golden " + QuoteToken(a[0].text) + " must be a .png file");
            return false;
        }
        if (a.size() == 2) {
            float tolerance = 0.0f;
            if (!Float(a[1], "tolerance", tolerance)) return false;
            if (tolerance < 0.0f || tolerance > 1.0f) {
                Error(lineNo, a[1].column, "tolerance " + QuoteToken(a[1].text) + " must be a fraction from 0 to 1");
                return false;
            }
            c.tolerance = tolerance;
        }
        return true;
    }

    bool Parser::Parse(Commands::ExpectDistance& c, const ScriptToken& head, Args a) {
        if (!Count(head, a, 2, "expect distance", "D TOLERANCE") || !Float(a[0], "distance", c.distance) ||
            !Float(a[1], "tolerance", c.tolerance)) {
            return false;
        }
        if (c.distance < 0.0f) {
            Error(lineNo, a[0].column, "distance " + QuoteToken(a[0].text) + " must not be negative");
            return false;
        }
        if (c.tolerance < 0.0f) {
            Error(lineNo, a[1].column, "tolerance " + QuoteToken(a[1].text) + " must not be negative");
            return false;
        }
        return true;
    }

    bool Parser::Count(const ScriptToken& head, Args args, std::size_t n, std::string_view label,
                       std::string_view usage) {
        if (args.size() == n) {
            return true;
        }
        const int column = args.size() > n ? args[n].column : head.column;
        Error(lineNo, column, "'" + std::string(label) + "' takes " + Plural(n, "argument") + " (" +
                              std::string(usage) + "), got " + std::to_string(args.size()));
        return false;
    }

    bool Parser::Float(const ScriptToken& t, std::string_view what, float& out) {
        const std::string prefix = std::string(what) + " " + QuoteToken(t.text);
        switch (ParseFloatToken(t.text, out)) {
            case NumberStatus::Ok:
                return true;
            case NumberStatus::NotFinite:
                Error(lineNo, t.column, prefix + " is not a finite number");
                return false;
            case NumberStatus::OutOfRange:
                Error(lineNo, t.column, prefix + " is beyond the range of a float");
                return false;
            case NumberStatus::NotANumber:
            case NumberStatus::NotWhole:
                break;
        }
        Error(lineNo, t.column, prefix + " is not a number");
        return false;
    }

    bool Parser::Integer(const ScriptToken& t, std::string_view what, std::int64_t lo, std::int64_t hi,
                         std::int64_t& out) {
        const std::string prefix = std::string(what) + " " + QuoteToken(t.text);
        std::int64_t value = 0;
        const NumberStatus s = ParseIntegerToken(t.text, value);
        if (s == NumberStatus::Ok && value >= lo && value <= hi) {
            out = value;
            return true;
        }
        if (s == NumberStatus::Ok || s == NumberStatus::OutOfRange) {
            Error(lineNo, t.column, prefix + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
        } else {
            Error(lineNo, t.column, prefix + " is not a whole number");
        }
        return false;
    }

    bool Parser::FrameCount(const ScriptToken& t, std::int64_t& out) {
        return Integer(t, "frame count", 1, ScriptLimits::MaxFrames, out);
    }

    bool Parser::AddFrames(const ScriptToken& head, std::int64_t frames) {
        explicitFrames += frames;
        if (explicitFrames > ScriptLimits::MaxFrames && !frameLimitReported) {
            frameLimitReported = true;
            Error(lineNo, head.column, "the script runs more than " + std::to_string(ScriptLimits::MaxFrames) +
                                       " frames in all");
            return false;
        }
        return !frameLimitReported;
    }

    bool Parser::Key(const ScriptToken& t, KeyboardKeys& out) {
        if (const auto key = KeyboardKeyFromName(t.text)) {
            out = *key;
            return true;
        }
        Error(lineNo, t.column, "unknown key " + QuoteToken(t.text) + DidYouMean(t.text, KeyboardKeyNames()));
        return false;
    }

    bool Parser::Button(const ScriptToken& t, MouseButtons& out) {
        if (const auto button = MouseButtonFromName(t.text)) {
            out = *button;
            return true;
        }
        Error(lineNo, t.column, "unknown mouse button " + QuoteToken(t.text) + DidYouMean(t.text, MouseButtonNames()));
        return false;
    }

    bool Parser::Point(const ScriptToken& x, const ScriptToken& y, std::string_view what, Maths::Vector2& out) {
        const std::string w(what);
        if (!Float(x, w + " x", out.x) || !Float(y, w + " y", out.y)) {
            return false;
        }
        if (out.x < 0.0f || out.y < 0.0f || out.x > static_cast<float>(windowWidth) ||
            out.y > static_cast<float>(windowHeight)) {
            Error(lineNo, x.column, w + " position (" + FormatNumber(out.x) + ", " + FormatNumber(out.y) +
                                    ") is outside the " + std::to_string(windowWidth) + "x" +
                                    std::to_string(windowHeight) + " window");
            return false;
        }
        return true;
    }

    bool Parser::OutputName(const ScriptToken& t, std::string_view what, std::string& out) {
        const std::string problem = CheckOutputName(t.text);
        if (!problem.empty()) {
            Error(lineNo, t.column, std::string(what) + " name " + QuoteToken(t.text) + " " + problem);
            return false;
        }
        const auto [it, inserted] = outputNameLines.emplace(std::string(t.text), lineNo);
        if (!inserted) {
            Error(lineNo, t.column, std::string(what) + " name " + QuoteToken(t.text) + " is already used on line " +
                                    std::to_string(it->second));
            return false;
        }
        out = std::string(t.text);
        return true;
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
