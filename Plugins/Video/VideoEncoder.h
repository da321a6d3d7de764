#pragma once
// Encodes a run's frames into a video file with FFmpeg's libraries, streaming: one frame in, its
// packets out, so memory does not grow with the run's length.
//
//   PendingFile file;                          // OutputFolder::BeginFile(name, file)
//   std::unique_ptr<VideoEncoder> video;
//   VideoEncoder::Open(file, *VideoFormatFor(name), {.width = w, .height = h}, video);
//   video->AddFrame(rgba);  ...                // every frame, in order, at the settings' size
//   video->Finish(); file.Commit();            // the name appears only now, whole
//
// Writes through the PendingFile's descriptor, never by path; RGBA is converted by libswscale
// (BT.601, limited range); a frame is shown for the periods (1 / fps each) it is given, one by
// default, from where the frame before it ends.
#include "Image.h"
#include "OutputFolder.h"
#include "Status.h"
#include "VideoFormat.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace NCL::Rendering {
    struct VideoSettings {
        int width = 0;
        int height = 0;
        int fps = 60;
        std::string encoder;  // libavcodec encoder name; empty: the format's default, else any
                              // encoder of its codec
    };

    class VideoEncoder {
    public:
        enum class Failure {
            None,
            NoEncoder,     // this FFmpeg has no such encoder (an environment problem: exit 3)
            EncoderSetup,  // the encoder or muxer refused the settings (exit 3)
            Write          // the file could not be written (exit 4)
        };

        ~VideoEncoder();
        VideoEncoder(const VideoEncoder&) = delete;
        VideoEncoder& operator=(const VideoEncoder&) = delete;

        // Opens encoder and muxer and writes the header into `file`, which must stay open until
        // Finish. On failure `failure` says which kind and the Status names the file and the
        // encoder ("<out>/run.mp4: FFmpeg has no encoder 'x' (libavcodec 59.37.100)").
        static Status Open(PendingFile& file, const VideoFormat& format, const VideoSettings& settings,
                           std::unique_ptr<VideoEncoder>& out, Failure& failure);

        // Encodes one frame, shown for `periods` >= 1 frame periods; it must have the settings' size.
        Status AddFrame(const Image& frame, std::int64_t periods = 1);
        // Flushes the encoder and writes the trailer; the caller then commits the file.
        Status Finish();

        std::int64_t Frames() const { return frames; }
        // The video's length in frame periods (Frames() when every frame had one).
        std::int64_t Periods() const { return nextPts; }
        // The encoder actually used ("libx264").
        const std::string& EncoderName() const { return encoderName; }

    private:
        struct State;
        VideoEncoder();
        Status Drain(bool flushing);

        std::unique_ptr<State> state;
        std::int64_t frames = 0;
        std::int64_t nextPts = 0;
        std::map<std::int64_t, std::int64_t> periodsAt;  // pts -> periods, until its packet is written
        std::string encoderName;
    };

    // "" when this FFmpeg has the encoder `encoder` (empty: the format's default, or any encoder of
    // its codec) and the format's muxer, else why ("FFmpeg has no video encoder 'x' for H.264 ...").
    std::string FindVideoEncoder(const VideoFormat& format, const std::string& encoder);

    // "libavformat 59.27.100, libavcodec 59.37.100, libswscale 6.7.100" (for messages and reports).
    std::string FFmpegVersions();
}
