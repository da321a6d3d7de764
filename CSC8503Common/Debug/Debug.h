#pragma once
// The tutorial's Debug calls, recorded as data (no GL here): the renderer reads the lines and text
// each frame and draws them.
#include "Matrix4.h"
#include "Vector2.h"
#include "Vector3.h"
#include "Vector4.h"

#include <string>
#include <vector>

namespace NCL {
    class Debug {
    public:
        struct DebugLineEntry {
            Maths::Vector3 start;
            Maths::Vector3 end;
            Maths::Vector4 colour;
            float time;  // seconds left; drawn while >= 0 after UpdateRenderables
        };
        struct DebugStringEntry {
            std::string text;
            Maths::Vector2 position;  // the tutorial's screen coordinates: 0-100 on each axis, (0, 0) top-left
            Maths::Vector4 colour;
        };

        // A line in world space, drawn for `time` seconds (0 = this frame only); no cap on count.
        static void DrawLine(const Maths::Vector3& start, const Maths::Vector3& end,
                             const Maths::Vector4& colour = Maths::Vector4(1, 1, 1, 1), float time = 0.0f);
        // The model matrix's X (red), Y (green) and Z (blue) axes from its origin, `scale` long.
        static void DrawAxisLines(const Maths::Matrix4& modelMatrix, float scale = 1.0f, float time = 0.0f);
        // Text for this frame only, at `position` in 0-100 screen coordinates (top-left origin).
        static void Print(const std::string& text, const Maths::Vector2& position,
                          const Maths::Vector4& colour = Maths::Vector4(1, 1, 1, 1));

        // Ages every line by dt, drops expired lines and all text; once per frame, after drawing.
        static void UpdateRenderables(float dt);
        static void Clear();

        static const std::vector<DebugLineEntry>& GetDebugLines() { return lineEntries; }
        static const std::vector<DebugStringEntry>& GetDebugStrings() { return stringEntries; }

        static constexpr Maths::Vector4 RED{1, 0, 0, 1};
        static constexpr Maths::Vector4 GREEN{0, 1, 0, 1};
        static constexpr Maths::Vector4 BLUE{0, 0, 1, 1};
        static constexpr Maths::Vector4 BLACK{0, 0, 0, 1};
        static constexpr Maths::Vector4 WHITE{1, 1, 1, 1};
        static constexpr Maths::Vector4 YELLOW{1, 1, 0, 1};
        static constexpr Maths::Vector4 MAGENTA{1, 0, 1, 1};
        static constexpr Maths::Vector4 CYAN{0, 1, 1, 1};

    private:
        static std::vector<DebugLineEntry> lineEntries;
        static std::vector<DebugStringEntry> stringEntries;
    };
}
