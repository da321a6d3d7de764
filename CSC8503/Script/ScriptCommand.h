#pragma once
// One parsed line of a demo script, and the limits the parser enforces. The language itself,
// and which commands take frames, is described at the top of ScriptRunner.h.
#include "KeyboardKeys.h"
#include "Mouse.h"
#include "Vector2.h"
#include "Vector3.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace NCL::CSC8503 {
    enum class ScriptCommandType {
        Window,          // window W H
        Camera,          // camera X Y Z PITCH YAW
        Mouse,           // mouse X Y
        Move,            // move DX DY
        Press,           // press KEY
        Release,         // release KEY
        Tap,             // tap KEY
        Hold,            // hold KEY FRAMES
        Click,           // click BUTTON [X Y]
        Wheel,           // wheel N
        Wait,            // wait FRAMES
        Screenshot,      // screenshot NAME.png
        Pickmap,         // pickmap NAME.png
        ExpectSelected,  // expect selected NAME|none
        ExpectHit,       // expect hit NAME|none
        ExpectDistance,  // expect distance D TOLERANCE
        ExpectSees,      // expect sees NAME|none        (what the last sight ray marked)
        ExpectImage,     // expect image GOLDEN.png [TOLERANCE]
        ExpectPick       // expect pick X Y NAME|none
    };

    // The command's keyword as a script spells it: "click", "expect selected", ...
    std::string_view ScriptCommandName(ScriptCommandType type);

    // True for the commands that look at a finished frame and change nothing:
    // screenshot, pickmap and the expect forms.
    bool IsObserver(ScriptCommandType type);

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

    // A parsed command. Only the fields its type names are meaningful; the rest keep their
    // defaults. Numbers are validated: finite, within float range and within the limits above.
    struct ScriptCommand {
        ScriptCommandType type = ScriptCommandType::Wait;
        int line = 0;     // 1-based line of the command in the script
        int column = 0;   // 1-based byte column of its first token

        int width = 0;                // Window: pixels, 1..MaxWindowSide
        int height = 0;               // Window
        Maths::Vector3 position;      // Camera: world position
        float pitch = 0.0f;           // Camera: degrees, -90..90
        float yaw = 0.0f;             // Camera: degrees, any finite value
        Maths::Vector2 point;         // Mouse, Click (when hasPoint): pointer in window pixels,
                                      // top-left origin, inside [0, W] x [0, H].
                                      // Move: raw motion (DX, DY), any finite values.
        bool hasPoint = false;        // Click: an X Y was given (always true for Mouse)
        KeyboardKeys key = KeyboardKeys::MAXVALUE;       // Press, Release, Tap, Hold
        MouseButtons button = MouseButtons::MAXVAL;      // Click
        std::int64_t frames = 0;      // Hold, Wait: 1..MaxFrames
        int wheel = 0;                // Wheel: notches, nonzero, |N| <= MaxWheel
        std::string name;             // Screenshot, Pickmap: relative path ending .png (validated:
                                      //   no absolute path, no '.', '..' or empty components, no
                                      //   backslash). ExpectSelected, ExpectHit, ExpectSees,
                                      //   ExpectPick: object name as written; empty means "none"
                                      //   (nothing selected / a miss / background).
                                      //   ExpectImage: the golden's path as written, ending .png,
                                      //   relative to the script's folder.
        float distance = 0.0f;        // ExpectDistance: expected hit distance, >= 0
        float tolerance = 0.0f;       // ExpectDistance: allowed |actual - distance|, >= 0
                                      // ExpectImage (when hasTolerance): the fraction of pixels,
                                      //   0..1, that may differ by more than 2 in a channel
        bool hasTolerance = false;    // ExpectImage: a TOLERANCE was given (else the driver's)
                                      // ExpectPick: `point` is the pixel (integers, inside the window)
    };
}
