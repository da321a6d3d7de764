#pragma once
// Screen-space overlay geometry on the CPU, no GL: text (stb_easy_font) and the cursor marker as
// coloured triangles in pixels, (0, 0) the top-left corner of the picture. Each vertex is six
// floats: x, y, r, g, b, a (OverlayVertexFloats).
#include <string_view>
#include <vector>

#include "Vector2.h"
#include "Vector4.h"

namespace NCL::CSC8503::Overlay {
    constexpr int OverlayVertexFloats = 6;

    // Pixel scale for text on a picture `height` pixels tall: 2.5 at 720 (stb_easy_font's
    // glyphs are about 7 pixels tall at scale 1), never below 1.
    float TextScale(int height);

    // Appends `text` with its top-left corner at `topLeft` (pixels), glyph units scaled by
    // `scale`, as triangles of `colour`, preceded by a dark outline (the glyphs drawn in
    // `outline` at eight offsets of about scale/2 pixels) so that it reads on any background.
    // Newlines start a new line. Storage grows as needed.
    void AppendText(std::vector<float>& out, std::string_view text, const Maths::Vector2& topLeft, float scale,
                    const Maths::Vector4& colour, const Maths::Vector4& outline = Maths::Vector4(0, 0, 0, 0.85f));

    // The tutorial's screen coordinates (0-100 on each axis, (0, 0) top-left) to pixels.
    Maths::Vector2 ScreenToPixels(const Maths::Vector2& position, int width, int height);

    // A mouse-pointer arrow with its tip at `tip` (pixels), white filled with a black outline,
    // about 20 * scale pixels tall.
    void AppendCursor(std::vector<float>& out, const Maths::Vector2& tip, float scale);
}
