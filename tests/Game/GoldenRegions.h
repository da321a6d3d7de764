#pragma once
// What a golden picture must show, checked by region on any driver (GoldenCompare.h checks the
// whole picture against the golden; these checks know where each element must be):
//  - SelectionColoured: the pixels the pick map of the same view gives to the selected object
//    (less a 1-pixel border) carry the selection colour's hue;
//  - LineDrawn: points along a debug line's projection (GLM's view and projection of the
//    camera, not the renderer's matrices) carry the line's colour;
//  - CursorAt: the pixels the cursor changes (frame against the same view drawn without it) sit
//    in the arrow's box at the mouse and fill the arrow's interior;
//  - TextCovers: the pixels text changes sit in the text lines' boxes (stb_easy_font's own width,
//    the renderer's scale and position rule) and each quarter of each box holds the line's colour.
// Each returns an AssertionResult that says what is missing. Thresholds are fractions of sampled
// pixels with a margin both ways, measured on llvmpipe and softpipe: the goldens' scenes pass at
// 98.6-100% (0.8-0.9 needed); with the renderer broken (selection drawn grey, debug lines not
// drawn, cursor 6 px right, text 10 px down) every check fails, the fractions at 0-10%.
#include <gtest/gtest.h>

#include <stb/stb_easy_font.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "Camera.h"
#include "Image.h"
#include "Vector2.h"
#include "Vector3.h"
#include "Vector4.h"

namespace GoldenRegions {
    using NCL::Rendering::Image;

    // A pixel has the hue of a colour whose channels are 0 or 1: its lit channels are at least 40,
    // within 0.6x of each other, and more than 2.5x (plus 10) every unlit one. Shading and shadow
    // keep the hue; grey, white, the orange cubes (about 200, 110, 50: neither red nor yellow) and
    // the other debug colours fail.
    inline bool HasHue(const std::uint8_t* p, const NCL::Maths::Vector4& colour) {
        const float c[3] = {colour.x, colour.y, colour.z};
        int lo = 255, hi = 0, unlitMax = 0, unlit = 0;
        for (int i = 0; i < 3; ++i) {
            if (c[i] >= 0.5f) lo = std::min<int>(lo, p[i]), hi = std::max<int>(hi, p[i]);
            else unlitMax = std::max<int>(unlitMax, p[i]), ++unlit;
        }
        if (unlit == 0) return p[0] >= 200 && p[1] >= 200 && p[2] >= 200;  // white
        return lo >= 40 && lo >= 0.6 * hi && lo > 2.5 * unlitMax + 10;
    }

    struct Box {
        double x0, y0, x1, y1;
        bool Holds(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
    };

    // The fraction of object `id`'s interior pick-map pixels (the pixel and its 4 neighbours all
    // `id`) whose frame pixel has `colour`'s hue; at least `minFraction` of at least 50 pixels.
    // Pixels in `covered` (what is drawn over the object: the cursor's box) are left out.
    template <typename DecodeID>
    testing::AssertionResult SelectionColoured(const Image& frame, const Image& pickMap, int id, DecodeID decode,
                                               const NCL::Maths::Vector4& colour, double minFraction = 0.9,
                                               const Box& covered = {-1, -1, -1, -1}) {
        int interior = 0, coloured = 0;
        for (int y = 1; y + 1 < pickMap.height; ++y) {
            for (int x = 1; x + 1 < pickMap.width; ++x) {
                if (covered.Holds(x, y) || decode(pickMap, x, y) != id || decode(pickMap, x - 1, y) != id || decode(pickMap, x + 1, y) != id ||
                    decode(pickMap, x, y - 1) != id || decode(pickMap, x, y + 1) != id) {
                    continue;
                }
                ++interior;
                coloured += HasHue(frame.Pixel(x, y), colour);
            }
        }
        if (interior < 50) {
            return testing::AssertionFailure() << "object " << id << " covers only " << interior
                                               << " interior pick-map pixels (50 needed)";
        }
        const double fraction = double(coloured) / interior;
        if (fraction < minFraction) {
            return testing::AssertionFailure() << "object " << id << ": " << coloured << " of " << interior
                                               << " pixels carry the selection colour (" << fraction * 100.0
                                               << "%, at least " << minFraction * 100.0 << "% needed)";
        }
        return testing::AssertionSuccess() << fraction;
    }

    // The tutorial camera's view-projection written with GLM (as tests/World/CameraRayTests.cpp).
    inline glm::dmat4 ViewProjection(const NCL::CSC8503::Camera& c, double aspect) {
        glm::dmat4 v = glm::rotate(glm::dmat4(1.0), glm::radians(-double(c.GetPitch())), glm::dvec3(1, 0, 0));
        v = glm::rotate(v, glm::radians(-double(c.GetYaw())), glm::dvec3(0, 1, 0));
        const NCL::Maths::Vector3 p = c.GetPosition();
        v = glm::translate(v, -glm::dvec3(p.x, p.y, p.z));
        return glm::perspective(glm::radians(double(c.GetFieldOfVision())), aspect, double(c.GetNearPlane()),
                                double(c.GetFarPlane())) *
               v;
    }

    // The mouse ray of pixel (px, py) (top-left origin) through its centre, from the near plane
    // (window depth 0, glm::unProject) towards the far plane: origin and unit direction.
    inline std::pair<glm::dvec3, glm::dvec3> MouseRay(const NCL::CSC8503::Camera& c, int px, int py, int width, int height) {
        const glm::dmat4 vp = ViewProjection(c, double(width) / height);
        const glm::dvec4 viewport(0, 0, width, height);
        const double wx = px + 0.5, wy = height - (py + 0.5);
        const glm::dvec3 n = glm::unProject(glm::dvec3(wx, wy, 0.0), glm::dmat4(1.0), vp, viewport);
        const glm::dvec3 f = glm::unProject(glm::dvec3(wx, wy, 1.0), glm::dmat4(1.0), vp, viewport);
        return {n, glm::normalize(f - n)};
    }

    // Points t = from..to (41 of them) along start-end, projected to pixels (top-left origin):
    // each in the picture passes when a pixel within 1 of it has `colour`'s hue. At least
    // `minFraction` of at least 5 points in the picture must pass (less than 1: a line may end
    // inside an object that hides its end). `visible(x, y, point)`, when given, leaves out the
    // points it says are hidden (PlainHits.h: an object nearer along the camera ray of the pixel).
    inline testing::AssertionResult LineDrawn(const Image& frame, const glm::dmat4& viewProj, const NCL::Maths::Vector3& start,
                                              const NCL::Maths::Vector3& end, const NCL::Maths::Vector4& colour,
                                              double minFraction = 0.8, double from = 0.05, double to = 0.95,
                                              const std::function<bool(int, int, const glm::dvec3&)>& visible = nullptr) {
        int inside = 0, passed = 0;
        for (int i = 0; i <= 40; ++i) {
            const double t = from + (to - from) * i / 40.0;
            const glm::dvec3 point(start.x + (end.x - start.x) * t, start.y + (end.y - start.y) * t,
                                   start.z + (end.z - start.z) * t);
            const glm::dvec4 clip = viewProj * glm::dvec4(point, 1.0);
            if (clip.w <= 0.0) continue;
            const double px = (clip.x / clip.w * 0.5 + 0.5) * frame.width;
            const double py = (0.5 - clip.y / clip.w * 0.5) * frame.height;
            const int x = int(std::floor(px)), y = int(std::floor(py));
            if (x < 1 || y < 1 || x + 1 >= frame.width || y + 1 >= frame.height) continue;
            if (visible && !visible(x, y, point)) continue;
            ++inside;
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; ++dy) {
                for (int dx = -1; dx <= 1 && !found; ++dx) found = HasHue(frame.Pixel(x + dx, y + dy), colour);
            }
            passed += found;
        }
        if (inside < 5) {
            return testing::AssertionFailure() << "only " << inside << " of 41 points of the line project, unhidden, into the picture";
        }
        const double fraction = double(passed) / inside;
        if (fraction < minFraction) {
            return testing::AssertionFailure() << passed << " of " << inside << " points along the line's projection carry "
                                               << "its colour (" << fraction * 100.0 << "%, at least "
                                               << minFraction * 100.0 << "% needed)";
        }
        return testing::AssertionSuccess() << fraction;
    }

    inline bool Changed(const Image& a, const Image& b, int x, int y) {
        const std::uint8_t* p = a.Pixel(x, y);
        const std::uint8_t* q = b.Pixel(x, y);
        return std::abs(p[0] - q[0]) > 24 || std::abs(p[1] - q[1]) > 24 || std::abs(p[2] - q[2]) > 24;
    }

    // The arrow of OverlayGeometry.cpp at scale 1 (its specification: tip at the mouse, pixels,
    // y down), for the interior test; 640 x 360 draws it at scale max(1, 360 / 720 * 1.5) = 1.
    inline bool InsideArrow(double x, double y) {
        static const double pts[][2] = {{0, 0}, {0, 16}, {4, 12.5}, {7, 19}, {9.5, 18}, {6.5, 11.5}, {11.5, 11.5}};
        bool in = false;
        for (int i = 0, j = 6; i < 7; j = i++) {
            if ((pts[i][1] > y) != (pts[j][1] > y) &&
                x < (pts[j][0] - pts[i][0]) * (y - pts[i][1]) / (pts[j][1] - pts[i][1]) + pts[i][0]) {
                in = !in;
            }
        }
        return in;
    }

    // `frame` (with the cursor at `mouse`) against `plain` (the same view without): every changed
    // pixel lies in the arrow's box grown by its 1.5-pixel border and 1 of antialiasing,
    // [mouse - 3, mouse + (11.5, 19) + 3]; and at least 90% of the pixels whose centre and the
    // centres 1 pixel away on each axis lie inside the arrow are white.
    inline testing::AssertionResult CursorAt(const Image& frame, const Image& plain, const NCL::Maths::Vector2& mouse) {
        const double x0 = mouse.x - 3, y0 = mouse.y - 3, x1 = mouse.x + 11.5 + 3, y1 = mouse.y + 19 + 3;
        int stray = 0, interior = 0, white = 0, sx = -1, sy = -1;
        for (int y = 0; y < frame.height; ++y) {
            for (int x = 0; x < frame.width; ++x) {
                if (Changed(frame, plain, x, y) && (x < x0 || x > x1 || y < y0 || y > y1)) {
                    ++stray, sx = x, sy = y;
                }
                const double u = x + 0.5 - mouse.x, v = y + 0.5 - mouse.y;
                if (InsideArrow(u, v) && InsideArrow(u - 1, v) && InsideArrow(u + 1, v) && InsideArrow(u, v - 1) &&
                    InsideArrow(u, v + 1)) {
                    ++interior;
                    white += HasHue(frame.Pixel(x, y), NCL::Maths::Vector4(1, 1, 1, 1));
                }
            }
        }
        if (stray > 0) {
            return testing::AssertionFailure() << stray << " changed pixels outside the cursor's box at the mouse, e.g. ("
                                               << sx << ", " << sy << ")";
        }
        if (interior < 20 || white < 0.9 * interior) {
            return testing::AssertionFailure() << white << " of the arrow's " << interior
                                               << " interior pixels at the mouse are white (90% needed)";
        }
        return testing::AssertionSuccess();
    }

    struct TextLine {
        std::string text;
        NCL::Maths::Vector2 position;  // the tutorial's 0-100 screen coordinates
        NCL::Maths::Vector4 colour;
    };

    // The renderer's rule (GameTechRenderer.h): top-left at position% of the picture, stb_easy_font
    // glyph units times max(1, height * 2.5 / 720); glyphs sit in the first 8 units of a line.
    inline Box TextBox(const TextLine& line, int width, int height) {
        const double scale = std::max(1.0, height * 2.5 / 720.0);
        std::string text = line.text;
        const double x = line.position.x * 0.01 * width, y = line.position.y * 0.01 * height;
        return {x, y, x + stb_easy_font_width(text.data()) * scale, y + 8 * scale};
    }

    // Every pixel `frame` changes from `plain` (the same view without text) lies in a line's box
    // grown by 3 (the outline and antialiasing), and each quarter of each box (by width) holds at
    // least 4 pixels of the line's colour.
    inline testing::AssertionResult TextCovers(const Image& frame, const Image& plain, const std::vector<TextLine>& lines) {
        std::vector<Box> boxes;
        for (const TextLine& l : lines) boxes.push_back(TextBox(l, frame.width, frame.height));
        int stray = 0, sx = -1, sy = -1;
        for (int y = 0; y < frame.height; ++y) {
            for (int x = 0; x < frame.width; ++x) {
                if (!Changed(frame, plain, x, y)) continue;
                bool in = false;
                for (const Box& b : boxes) in = in || (x >= b.x0 - 3 && x <= b.x1 + 3 && y >= b.y0 - 3 && y <= b.y1 + 3);
                if (!in) ++stray, sx = x, sy = y;
            }
        }
        if (stray > 0) {
            return testing::AssertionFailure() << stray << " changed pixels outside every text box, e.g. (" << sx << ", "
                                               << sy << ")";
        }
        for (size_t i = 0; i < lines.size(); ++i) {
            const Box& b = boxes[i];
            for (int q = 0; q < 4; ++q) {
                const int qx0 = int(b.x0 + (b.x1 - b.x0) * q / 4), qx1 = int(b.x0 + (b.x1 - b.x0) * (q + 1) / 4);
                int coloured = 0;
                for (int y = std::max(0, int(b.y0)); y <= std::min(frame.height - 1, int(b.y1)); ++y) {
                    for (int x = std::max(0, qx0); x < std::min(frame.width, qx1); ++x) {
                        coloured += HasHue(frame.Pixel(x, y), lines[i].colour);
                    }
                }
                if (coloured < 4) {
                    return testing::AssertionFailure() << "'" << lines[i].text << "': quarter " << q + 1 << " of its box ["
                                                       << b.x0 << ", " << b.x1 << "] x [" << b.y0 << ", " << b.y1
                                                       << "] holds " << coloured << " pixels of its colour (4 needed)";
                }
            }
        }
        return testing::AssertionSuccess();
    }
}
