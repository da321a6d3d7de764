#include "Image.h"

#include <algorithm>

namespace NCL::Rendering {
    void FlipRows(std::uint8_t* data, std::size_t rowBytes, int rows) {
        for (int top = 0, bottom = rows - 1; top < bottom; ++top, --bottom) {
            std::swap_ranges(data + static_cast<std::size_t>(top) * rowBytes,
                             data + static_cast<std::size_t>(top + 1) * rowBytes,
                             data + static_cast<std::size_t>(bottom) * rowBytes);
        }
    }
}
