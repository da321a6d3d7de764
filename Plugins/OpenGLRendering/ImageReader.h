#pragma once
// Image input through stb_image (PNG, and the other formats stb_image reads), always converted to
// 8-bit RGBA with row 0 at the top. For golden-image comparisons and textures.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "Image.h"
#include "RenderStatus.h"

namespace NCL::Rendering {
    // Decodes `size` bytes; on failure `out` is untouched and the status gives stb's reason.
    Status DecodeImage(const std::uint8_t* data, std::size_t size, Image& out);
    // Reads and decodes a file: "<path>: <strerror>" when it cannot be read, "<path>: <stb's
    // reason>" when it is not an image stb_image understands.
    Status ReadImage(const std::filesystem::path& path, Image& out);
}
