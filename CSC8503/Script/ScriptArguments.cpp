// The arguments of each command, and the readers of numbers, keys, buttons, pixels and names:
// each reports a problem at its token's column and returns false.
#include "ScriptLineParser.h"

#include "InputNames.h"
#include "ScriptOutputNames.h"

#include <cstdio>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace {
    std::string FormatNumber(double v) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%g", v);
        return buf;
    }

    std::string Plural(std::size_t n, std::string_view word) {
        return std::to_string(n) + " " + std::string(word) + (n == 1 ? "" : "s");
    }
}

namespace NCL::CSC8503::Detail {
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
