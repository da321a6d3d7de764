#pragma once
// The video files the demo writes (--video NAME), chosen by the name's extension, and the limits
// checked before the first frame.
//   .mp4   H.264 (libx264 by default), yuv420p: plays in every browser
//   .webm  VP9 (libvpx-vp9 by default), yuv420p
//   .gif   GIF (FFmpeg's own encoder), 8-bit RGB 3-3-2 with error-diffusion dithering
#include <string>
#include <string_view>

namespace NCL::Rendering {
    struct VideoFormat {
        const char* extension;       // ".mp4"
        const char* muxer;           // libavformat's short name: "mp4"
        const char* codec;           // what the format carries, for messages: "H.264"
        const char* defaultEncoder;  // libavcodec's encoder tried first: "libx264"
        bool evenSize;               // yuv420p halves the chroma planes: width and height must be even
    };

    // The format for `name`'s extension (lower case), or null.
    const VideoFormat* VideoFormatFor(std::string_view name);
    // ".mp4 (H.264), .webm (VP9) or .gif", for messages.
    std::string KnownVideoFormats();

    // The largest frame (H.264 level 6.2, kept for every format) and frame rate a video may have.
    inline constexpr int MaxVideoSide = 8192;
    inline constexpr long long MaxVideoPixels = 8192LL * 4320LL;
    inline constexpr int MaxVideoFps = 240;

    // "" when a WxH video in `format` can be written, else why (to follow "--video 'x.mp4': ").
    std::string CheckVideoSize(const VideoFormat& format, int width, int height);
}
