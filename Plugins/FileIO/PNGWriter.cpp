#include "PNGWriter.h"

#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "AtomicFile.h"

namespace NCL::Rendering::PNGWriterDetail {
    // zlib in place of stb's compressor. `quality` carries the zlib level (stb passes
    // stbi_write_png_compression_level); the strategy is set per call under the encoder's lock.
    int strategy = Z_RLE;
    int chunksWanted = 1;

    // Inputs above this are cut into `chunksWanted` equal pieces deflated in parallel, as pigz does: each
    // piece is an independent raw deflate stream ended by a sync flush (the last by Z_FINISH), so
    // their concatenation is one valid stream; the Adler-32s combine with adler32_combine. The
    // cut depends only on the input length, so the bytes do not depend on the number of cores.
    constexpr int kChunkThreshold = 256 * 1024;

    struct Piece {
        const unsigned char* data = nullptr;
        uInt length = 0;
        bool last = false;
        std::vector<unsigned char> out;
        uLong adler = 1;
        bool ok = false;
    };

    void DeflatePiece(Piece& piece, int level) {
        piece.adler = adler32(1L, piece.data, piece.length);
        z_stream stream{};
        if (deflateInit2(&stream, level, Z_DEFLATED, -15, 8, strategy) != Z_OK) {
            return;
        }
        piece.out.resize(deflateBound(&stream, piece.length) + 64);
        stream.next_in = const_cast<unsigned char*>(piece.data);
        stream.avail_in = piece.length;
        stream.next_out = piece.out.data();
        stream.avail_out = static_cast<uInt>(piece.out.size());
        const int result = deflate(&stream, piece.last ? Z_FINISH : Z_SYNC_FLUSH);
        piece.ok = piece.last ? result == Z_STREAM_END : (result == Z_OK && stream.avail_in == 0 && stream.avail_out > 0);
        piece.out.resize(stream.total_out);
        deflateEnd(&stream);
    }

    unsigned char* ZlibCompress(unsigned char* data, int length, int* outLength, int quality) {
        const int chunks = length > kChunkThreshold ? chunksWanted : 1;
        std::vector<Piece> pieces(static_cast<size_t>(chunks));
        const int step = length / chunks;
        for (int i = 0; i < chunks; ++i) {
            Piece& piece = pieces[static_cast<size_t>(i)];
            piece.data = data + static_cast<size_t>(i) * static_cast<size_t>(step);
            piece.length = static_cast<uInt>(i == chunks - 1 ? length - i * step : step);
            piece.last = i == chunks - 1;
        }
        {
            std::vector<std::jthread> workers;
            for (size_t i = 1; i < pieces.size(); ++i) {
                workers.emplace_back([&pieces, i, quality] { DeflatePiece(pieces[i], quality); });
            }
            DeflatePiece(pieces[0], quality);
        }
        size_t total = 2 + 4;
        uLong adler = 1;
        for (const Piece& piece : pieces) {
            if (!piece.ok) {
                return nullptr;
            }
            total += piece.out.size();
            adler = adler32_combine(adler, piece.adler, static_cast<z_off_t>(piece.length));
        }
        auto* out = static_cast<unsigned char*>(std::malloc(total));
        if (!out) {
            return nullptr;
        }
        unsigned char* o = out;
        *o++ = 0x78;  // CMF: deflate, 32 KiB window
        *o++ = 0x01;  // FLG: no dictionary, (0x78 * 256 + 0x01) % 31 == 0
        for (const Piece& piece : pieces) {
            std::memcpy(o, piece.out.data(), piece.out.size());
            o += piece.out.size();
        }
        for (int shift = 24; shift >= 0; shift -= 8) {
            *o++ = static_cast<unsigned char>((adler >> shift) & 0xFF);
        }
        *outLength = static_cast<int>(total);
        return out;
    }

    unsigned int Crc32(unsigned char* data, int length) {
        return static_cast<unsigned int>(crc32(0L, data, static_cast<uInt>(length)));
    }
}

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#define STBIW_ZLIB_COMPRESS NCL::Rendering::PNGWriterDetail::ZlibCompress
#define STBIW_CRC32 NCL::Rendering::PNGWriterDetail::Crc32
#include "StbHeaders.h"

namespace NCL::Rendering {
    namespace {
        // stb's settings are globals of this file; one encode at a time.
        std::mutex encoderMutex;
    }

    Status EncodePNG(const Image& image, std::vector<std::uint8_t>& out, const PNGOptions& options) {
        if (image.width < 1 || image.height < 1 ||
            image.rgba.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4) {
            return Status::Error("PNG encode: image is empty or its size is inconsistent");
        }
        if (options.filter < -1 || options.filter > 4 || options.zlibLevel < 0 || options.zlibLevel > 9 ||
            options.zlibStrategy < Z_DEFAULT_STRATEGY || options.zlibStrategy > Z_FIXED || options.deflateChunks < 1 ||
            options.deflateChunks > 64) {
            return Status::Error("PNG encode: filter, zlib level, strategy or chunk count out of range");
        }
        int length = 0;
        unsigned char* png = nullptr;
        {
            std::lock_guard lock(encoderMutex);
            stbi_write_force_png_filter = options.filter;
            stbi_write_png_compression_level = options.zlibLevel;
            PNGWriterDetail::strategy = options.zlibStrategy;
            PNGWriterDetail::chunksWanted = options.deflateChunks;
            png = stbi_write_png_to_mem(image.rgba.data(), static_cast<int>(image.RowBytes()), image.width,
                                        image.height, 4, &length);
        }
        if (!png) {
            return Status::Error("PNG encode: out of memory");
        }
        out.assign(png, png + length);
        STBIW_FREE(png);
        return Status::Ok();
    }

    Status WritePNG(const std::filesystem::path& path, const Image& image, const PNGOptions& options) {
        std::vector<std::uint8_t> png;
        if (Status encoded = EncodePNG(image, png, options); !encoded) {
            return Status::Error(path.string() + ": " + encoded.Message());
        }
        return WriteFileAtomically(path, png.data(), png.size());
    }

    Status WritePNG(OutputFolder& folder, std::string_view name, const Image& image, const PNGOptions& options) {
        std::vector<std::uint8_t> png;
        if (Status encoded = EncodePNG(image, png, options); !encoded) {
            return Status::Error(folder.Display(name) + ": " + encoded.Message());
        }
        return folder.WriteFile(name, png.data(), png.size());
    }
}
