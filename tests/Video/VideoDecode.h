#pragma once
// Test oracle: a video file decoded with FFmpeg's libraries into RGBA frames (libswscale, BT.601
// limited range, the matrix the encoder tags), and the PSNR of two RGB pictures.
#include "Image.h"

#include <string>
#include <vector>

namespace VideoDecode {
    struct Decoded {
        std::string error;   // empty when the file decoded
        std::string codec;   // "h264", "vp9", "gif"
        int width = 0;
        int height = 0;
        double fps = 0.0;    // the stream's frame rate (r_frame_rate)
        std::vector<NCL::Rendering::Image> frames;
        std::vector<double> seconds;  // each frame's presentation time (best-effort timestamp)
    };
    Decoded DecodeVideo(const std::string& path);
    // Peak signal-to-noise ratio over R, G and B, in dB (alpha ignored); infinity when equal.
    double Psnr(const NCL::Rendering::Image& a, const NCL::Rendering::Image& b);
}
