#pragma once
// The script language: one struct per command (the complete list, with what each takes and
// does), ScriptCommand as their variant, and the limits the parser enforces. How commands turn
// into frames is ScriptRunner.h; what the parser accepts and how it reports is ScriptParser.h.
// One command per line; '#' starts a comment; blank lines are ignored; words (commands, keys,
// buttons, "none") are case-insensitive, names are not. Numbers are finite and within the limits.
#include "KeyboardKeys.h"
#include "Mouse.h"
#include "Vector2.h"
#include "Vector3.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace NCL::CSC8503 {
    // Where a command was written: 1-based line, and 1-based byte column of its first token.
    struct CommandPlace {
        int line = 0;
        int column = 0;
    };

    // A command that looks at the latest frame and changes nothing: it takes no frame of its own
    // and runs after the frame has been updated and drawn (ScriptFrame::after).
    struct Observation : CommandPlace {};

    namespace Commands {
        // window W H: first command only; the window in pixels, 1..MaxWindowSide each; no frame.
        struct Window : CommandPlace {
            static constexpr std::string_view keyword = "window";
            int width = 0;
            int height = 0;
        };
        // camera X Y Z PITCH YAW: the camera's world position, pitch (-90..90) and yaw in degrees,
        // applied before the next frame's update; no frame.
        struct Camera : CommandPlace {
            static constexpr std::string_view keyword = "camera";
            Maths::Vector3 position;
            float pitch = 0.0f;
            float yaw = 0.0f;
        };
        // mouse X Y: warps the pointer to a window pixel (top-left origin, inside [0, W] x [0, H]);
        // a warp is not motion; no frame.
        struct Mouse : CommandPlace {
            static constexpr std::string_view keyword = "mouse";
            Maths::Vector2 pixel;
        };
        // move DX DY: 1 frame of raw mouse motion (any finite values); the pointer moves by it,
        // clamped to the window; GetRelativePosition is the motion times the sensitivity (0.07).
        struct Move : CommandPlace {
            static constexpr std::string_view keyword = "move";
            Maths::Vector2 motion;
        };
        // press KEY: the key is down from the next frame until released; no frame.
        struct Press : CommandPlace {
            static constexpr std::string_view keyword = "press";
            KeyboardKeys key = KeyboardKeys::MAXVALUE;
        };
        // release KEY: the key is up from the next frame; no frame.
        struct Release : CommandPlace {
            static constexpr std::string_view keyword = "release";
            KeyboardKeys key = KeyboardKeys::MAXVALUE;
        };
        // tap KEY: 1 frame with the key pressed; up from the frame after.
        struct Tap : CommandPlace {
            static constexpr std::string_view keyword = "tap";
            KeyboardKeys key = KeyboardKeys::MAXVALUE;
        };
        // hold KEY FRAMES: FRAMES frames (1..MaxFrames) with the key down; up from the frame after.
        struct Hold : CommandPlace {
            static constexpr std::string_view keyword = "hold";
            KeyboardKeys key = KeyboardKeys::MAXVALUE;
            std::int64_t frames = 0;
        };
        // click BUTTON [X Y]: as `mouse X Y` when a pixel is given, then 1 frame with the button
        // pressed; up from the frame after.
        struct Click : CommandPlace {
            static constexpr std::string_view keyword = "click";
            MouseButtons button = MouseButtons::MAXVAL;
            std::optional<Maths::Vector2> pixel;
        };
        // wheel N: 1 frame with GetWheelMovement() == N (N != 0, |N| <= MaxWheel).
        struct Wheel : CommandPlace {
            static constexpr std::string_view keyword = "wheel";
            int notches = 0;
        };
        // wait FRAMES: FRAMES frames (1..MaxFrames) with nothing new.
        struct Wait : CommandPlace {
            static constexpr std::string_view keyword = "wait";
            std::int64_t frames = 0;
        };
        // screenshot NAME.png: the latest frame, written to NAME.png under the output folder.
        // `file` is relative, ends in .png, and has no '.', '..' or empty component nor a backslash.
        struct Screenshot : Observation {
            static constexpr std::string_view keyword = "screenshot";
            std::string file;
        };
        // pickmap NAME.png: the latest frame's object-ID picture, as `screenshot` writes a frame.
        struct Pickmap : Observation {
            static constexpr std::string_view keyword = "pickmap";
            std::string file;
        };
        // expect selected NAME|none: the selected object is NAME (`object` empty: nothing).
        struct ExpectSelected : Observation {
            static constexpr std::string_view keyword = "expect selected";
            std::string object;
        };
        // expect hit NAME|none: the last ray cast (mouse or sight) hit NAME (empty: missed).
        struct ExpectHit : Observation {
            static constexpr std::string_view keyword = "expect hit";
            std::string object;
        };
        // expect distance D TOLERANCE: the last ray hit at a distance within TOLERANCE (>= 0) of D (>= 0).
        struct ExpectDistance : Observation {
            static constexpr std::string_view keyword = "expect distance";
            float distance = 0.0f;
            float tolerance = 0.0f;
        };
        // expect sees NAME|none: what the selection's last sight ray marked (empty: nothing).
        struct ExpectSees : Observation {
            static constexpr std::string_view keyword = "expect sees";
            std::string object;
        };
        // expect image GOLDEN.png [TOLERANCE]: the latest frame against the golden (a path ending
        // .png, relative to the script's folder); TOLERANCE, 0..1, is the fraction of pixels that
        // may differ by more than 2 in a channel (none given: the driver's tolerance).
        struct ExpectImage : Observation {
            static constexpr std::string_view keyword = "expect image";
            std::string golden;
            std::optional<float> tolerance;
        };
        // expect pick X Y NAME|none: the latest frame's pick map shows NAME at pixel (X, Y), whole
        // numbers inside the window (empty: the background).
        struct ExpectPick : Observation {
            static constexpr std::string_view keyword = "expect pick";
            int x = 0;
            int y = 0;
            std::string object;
        };
    }

    // One parsed command. The order of the alternatives is the order the parser suggests words in.
    using ScriptCommand =
        std::variant<Commands::Window, Commands::Camera, Commands::Mouse, Commands::Move, Commands::Press,
                     Commands::Release, Commands::Tap, Commands::Hold, Commands::Click, Commands::Wheel,
                     Commands::Wait, Commands::Screenshot, Commands::Pickmap, Commands::ExpectSelected,
                     Commands::ExpectHit, Commands::ExpectDistance, Commands::ExpectSees, Commands::ExpectImage,
                     Commands::ExpectPick>;

    // For std::visit: one callable made of several lambdas, one per alternative (or a generic one).
    template <class... F>
    struct Overloaded : F... {
        using F::operator()...;
    };
    template <class... F>
    Overloaded(F...) -> Overloaded<F...>;  // clang 14 deduces no aggregate template arguments

    namespace Detail {
        template <class V>
        struct KeywordsOf;
        template <class... C>
        struct KeywordsOf<std::variant<C...>> {
            static constexpr std::array<std::string_view, sizeof...(C)> value{C::keyword...};
        };
    }

    // Every command's keyword as a script spells it ("click", "expect selected", ...), in the
    // order of ScriptCommand's alternatives: the language's one list.
    inline constexpr auto ScriptCommandKeywords = Detail::KeywordsOf<ScriptCommand>::value;

    // The command's keyword.
    std::string_view ScriptCommandName(const ScriptCommand& c);
    // Where the command was written.
    const CommandPlace& PlaceOf(const ScriptCommand& c);
    // True for screenshot, pickmap and the expect forms (the Observation alternatives).
    bool IsObserver(const ScriptCommand& c);

    // Limits, each enforced by the parser with an error naming the place.
    struct ScriptLimits {
        static constexpr int           MaxWindowSide = 16384;          // window W H: 1..this each
        static constexpr std::int64_t  MaxFrames     = 10'000'000;     // per wait/hold, and in all
        static constexpr std::size_t   MaxLineBytes  = 4096;           // bytes per line, newline excluded
        static constexpr std::size_t   MaxScriptBytes = 64u << 20;     // whole file
        static constexpr std::size_t   MaxCommands   = 1'000'000;      // commands in one script
        static constexpr int           MaxWheel      = 1000;           // |wheel N|, N != 0
        static constexpr std::size_t   MaxNameBytes  = 255;            // screenshot/pickmap names
        static constexpr std::size_t   MaxErrors     = 50;             // then the parser stops
        static constexpr float         MaxPitch      = 90.0f;          // |camera PITCH|, degrees
    };

    // Every frame lasts exactly this long, whatever the wall clock does.
    constexpr float ScriptFrameTime = 1.0f / 60.0f;
}
