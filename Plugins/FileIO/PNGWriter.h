#pragma once
// PNG output: stb_image_write's PNG writer with its compressor replaced (STBIW_ZLIB_COMPRESS) by
// zlib at a fast level and one fixed row filter instead of stb's per-row search over all five,
// and zlib's crc32 in place of stb's bytewise one. The output is deterministic: the same pixels
// and options give the same bytes (for a given zlib build).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "Image.h"
#include "OutputFolder.h"
#include "Status.h"

namespace NCL::Rendering {
    struct PNGOptions {
        // PNG row filter for every row: 0 none, 1 sub, 2 up, 3 average, 4 Paeth; -1 lets stb pick
        // per row by trying all five (its default, several times slower).
        int filter = 1;
        // zlib level 0..9 (1 fastest that compresses); stb's own compressor uses 8.
        int zlibLevel = 1;
        // zlib strategy: Z_DEFAULT_STRATEGY (0), Z_FILTERED (1), Z_HUFFMAN_ONLY (2), Z_RLE (3).
        // Z_RLE finds the long runs of a rendered frame's flat colours at a fraction of the cost.
        int zlibStrategy = 3;
        // 1..64: an image over 256 KiB of filtered data is cut into this many pieces, deflated
        // on as many threads and joined into one zlib stream (pigz's method). The bytes depend on
        // this number, not on the machine's cores; 1 gives zlib's single stream. On a shared
        // 2-core machine 4 chunks ranged from no gain to 1.6x over 1, for under 1% more bytes;
        // png-encode-bench prints both.
        int deflateChunks = 4;
    };

    // Encodes RGBA8 to PNG bytes in `out` (replaced). Fails on an empty or inconsistent image,
    // an option out of range or when memory runs out.
    Status EncodePNG(const Image& image, std::vector<std::uint8_t>& out, const PNGOptions& options = {});

    // EncodePNG, then WriteFileAtomically (see AtomicFile.h): "<path>: <reason>" on failure, and
    // no partial file.
    Status WritePNG(const std::filesystem::path& path, const Image& image, const PNGOptions& options = {});
    // EncodePNG, then OutputFolder::WriteFile: the same guarantees, relative to the folder's
    // descriptor and never through a link ("<folder>/<name>: <reason>" on failure).
    Status WritePNG(OutputFolder& folder, std::string_view name, const Image& image, const PNGOptions& options = {});
}
