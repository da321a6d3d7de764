#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace NCL::Rendering {
    // An 8-bit RGBA image, tightly packed, row 0 at the top (the order of PNG and of screen
    // coordinates; OpenGL's glReadPixels gives row 0 at the bottom, see FlipRows).
    struct Image {
        int width = 0;
        int height = 0;
        std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

        Image() = default;
        Image(int width, int height)
            : width(width), height(height), rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {}

        std::size_t RowBytes() const { return static_cast<std::size_t>(width) * 4; }
        std::uint8_t* Pixel(int x, int y) { return rgba.data() + static_cast<std::size_t>(y) * RowBytes() + static_cast<std::size_t>(x) * 4; }
        const std::uint8_t* Pixel(int x, int y) const {
            return rgba.data() + static_cast<std::size_t>(y) * RowBytes() + static_cast<std::size_t>(x) * 4;
        }
    };

    // Reverses the order of `rows` rows of `rowBytes` bytes each, in place: row 0 swaps with row
    // rows-1, and so on; a middle row (odd count) stays. Turns bottom-left origin into top-left.
    void FlipRows(std::uint8_t* data, std::size_t rowBytes, int rows);
}
