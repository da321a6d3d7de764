#pragma once
#include <cstdint>
#include <vector>

#include "Image.h"

namespace NCL::Rendering::Tools {
    // stb_image_write's PNG encoder exactly as shipped: its own deflate at level 8 and the
    // per-row search over all five filters. The reference the benchmark compares against.
    bool EncodeWithStbDefaults(const Image& image, std::vector<std::uint8_t>& out);
}
