#pragma once
// PNG output: stb_image_write with zlib as its compressor (fast level, one fixed row filter) and
// zlib's crc32. The same pixels and options give the same bytes (for a given zlib build).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "Image.h"
#include "OutputFolder.h"
#include "Status.h"

namespace NCL::Rendering {
    struct PNGOptions {
        // Row filter for every row: 0 none, 1 sub, 2 up, 3 average, 4 Paeth; -1: stb picks per row.
        int filter = 1;
        // zlib level 0..9 (1 fastest that compresses); stb's own compressor uses 8.
        int zlibLevel = 1;
        // zlib strategy: Z_DEFAULT_STRATEGY (0), Z_FILTERED (1), Z_HUFFMAN_ONLY (2), Z_RLE (3).
        int zlibStrategy = 3;
        // 1..64: over 256 KiB of filtered data, deflated in this many pieces on as many threads and
        // joined into one stream (pigz's method); the bytes depend on this number, not the cores.
        int deflateChunks = 4;
    };

    // Encodes RGBA8 to PNG bytes in `out` (replaced). Fails on an empty or inconsistent image,
    // an option out of range or when memory runs out.
    Status EncodePNG(const Image& image, std::vector<std::uint8_t>& out, const PNGOptions& options = {});

    // EncodePNG, then WriteFileAtomically: "<path>: <reason>" on failure, and no partial file.
    Status WritePNG(const std::filesystem::path& path, const Image& image, const PNGOptions& options = {});
    // EncodePNG, then OutputFolder::WriteFile: the same, relative to the folder, never via a link.
    Status WritePNG(OutputFolder& folder, std::string_view name, const Image& image, const PNGOptions& options = {});
}
