#include "OverlayGeometry.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using NCL::Maths::Vector2;
using NCL::Maths::Vector4;

namespace {
    struct EasyFontVertex {  // stb_easy_font's output: x, y, z, 4 colour bytes
        float x, y, z;
        unsigned char rgba[4];
    };
    static_assert(sizeof(EasyFontVertex) == 16);

    void PushVertex(std::vector<float>& out, float x, float y, const Vector4& c) {
        out.insert(out.end(), {x, y, c.x, c.y, c.z, c.w});
    }

    // stb_easy_font's quads for one line of text, in glyph units from (0, 0).
    std::vector<EasyFontVertex> GlyphQuads(std::string_view line) {
        std::string text(line);
        std::vector<EasyFontVertex> vertices(64 + text.size() * 64);
        unsigned char white[4] = {255, 255, 255, 255};
        for (;;) {
            const int bytes = static_cast<int>(vertices.size() * sizeof(EasyFontVertex));
            const int quads = stb_easy_font_print(0.0f, 0.0f, text.data(), white, vertices.data(), bytes);
            if (static_cast<size_t>(quads) * 4 < vertices.size()) {
                vertices.resize(static_cast<size_t>(quads) * 4);
                return vertices;
            }
            vertices.resize(vertices.size() * 2);  // may have been cut short: grow and redo
        }
    }

    void AppendQuads(std::vector<float>& out, const std::vector<EasyFontVertex>& quads, float x, float y, float scale,
                     const Vector4& colour) {
        for (size_t q = 0; q + 3 < quads.size(); q += 4) {
            const EasyFontVertex* v = &quads[q];
            auto px = [&](int i) { return x + v[i].x * scale; };
            auto py = [&](int i) { return y + v[i].y * scale; };
            PushVertex(out, px(0), py(0), colour);
            PushVertex(out, px(1), py(1), colour);
            PushVertex(out, px(2), py(2), colour);
            PushVertex(out, px(0), py(0), colour);
            PushVertex(out, px(2), py(2), colour);
            PushVertex(out, px(3), py(3), colour);
        }
    }

    // The arrow, tip at the origin, in units of one pixel at scale 1 (y down): a concave outline
    // split into triangles that share the tip.
    constexpr float ArrowPoints[][2] = {{0, 0}, {0, 16}, {4, 12.5f}, {7, 19}, {9.5f, 18}, {6.5f, 11.5f}, {11.5f, 11.5f}};
    constexpr int ArrowTriangles[][3] = {{0, 1, 2}, {0, 2, 5}, {0, 5, 6}, {2, 3, 4}, {2, 4, 5}};

    void AppendArrow(std::vector<float>& out, const Vector2& tip, float scale, float grow, const Vector4& colour) {
        // `grow` pushes every point away from the arrow's centroid by that many pixels, for the
        // outline drawn underneath.
        float cx = 0.0f;
        float cy = 0.0f;
        for (const auto& p : ArrowPoints) {
            cx += p[0];
            cy += p[1];
        }
        cx /= static_cast<float>(std::size(ArrowPoints));
        cy /= static_cast<float>(std::size(ArrowPoints));
        for (const auto& t : ArrowTriangles) {
            for (int i : t) {
                float x = ArrowPoints[i][0] * scale;
                float y = ArrowPoints[i][1] * scale;
                const float dx = x - cx * scale;
                const float dy = y - cy * scale;
                const float len = std::sqrt(dx * dx + dy * dy);
                if (len > 0.0f) {
                    x += dx / len * grow;
                    y += dy / len * grow;
                }
                PushVertex(out, tip.x + x, tip.y + y, colour);
            }
        }
    }
}

float Overlay::TextScale(int height) { return std::max(1.0f, static_cast<float>(height) * (2.5f / 720.0f)); }

Vector2 Overlay::ScreenToPixels(const Vector2& position, int width, int height) {
    return Vector2(position.x * 0.01f * static_cast<float>(width), position.y * 0.01f * static_cast<float>(height));
}

void Overlay::AppendText(std::vector<float>& out, std::string_view text, const Vector2& topLeft, float scale,
                         const Vector4& colour, const Vector4& outline) {
    const float lineHeight = 12.0f * scale;
    const float o = std::max(1.0f, std::round(scale * 0.5f));
    const float offsets[8][2] = {{-o, -o}, {0, -o}, {o, -o}, {-o, 0}, {o, 0}, {-o, o}, {0, o}, {o, o}};
    float y = topLeft.y;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) {
            end = text.size();
        }
        const std::vector<EasyFontVertex> quads = GlyphQuads(text.substr(start, end - start));
        if (outline.w > 0.0f) {
            for (const auto& d : offsets) {
                AppendQuads(out, quads, topLeft.x + d[0], y + d[1], scale, outline);
            }
        }
        AppendQuads(out, quads, topLeft.x, y, scale, colour);
        y += lineHeight;
        start = end + 1;
    }
}

void Overlay::AppendCursor(std::vector<float>& out, const Vector2& tip, float scale) {
    const float border = std::max(1.0f, 1.5f * scale);
    AppendArrow(out, tip, scale, border, Vector4(0, 0, 0, 1));
    AppendArrow(out, tip, scale, 0.0f, Vector4(1, 1, 1, 1));
}
