#include "VideoEncoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace NCL::Rendering {
    namespace {
        std::string AvError(int code) {
            char text[AV_ERROR_MAX_STRING_SIZE] = {};
            av_strerror(code, text, sizeof text);
            return text;
        }
        // avio_alloc_context's write callback lost its const in libavformat 61.
#if LIBAVFORMAT_VERSION_MAJOR >= 61
        using WriteData = const std::uint8_t*;
#else
        using WriteData = std::uint8_t*;
#endif
        std::string Version(const char* name, unsigned v) {
            return std::string(name) + " " + std::to_string(AV_VERSION_MAJOR(v)) + "." +
                   std::to_string(AV_VERSION_MINOR(v)) + "." + std::to_string(AV_VERSION_MICRO(v));
        }
    }

    std::string FFmpegVersions() {
        return Version("libavformat", avformat_version()) + ", " + Version("libavcodec", avcodec_version()) + ", " +
               Version("libswscale", swscale_version());
    }

    namespace {
        const AVCodec* FindCodec(const VideoFormat& format, const std::string& encoder) {
            if (!encoder.empty()) {
                return avcodec_find_encoder_by_name(encoder.c_str());
            }
            if (const AVCodec* preferred = avcodec_find_encoder_by_name(format.defaultEncoder)) {
                return preferred;
            }
            const AVOutputFormat* muxer = av_guess_format(format.muxer, nullptr, nullptr);
            return muxer ? avcodec_find_encoder(muxer->video_codec) : nullptr;  // another encoder of the codec
        }
    }

    std::string FindVideoEncoder(const VideoFormat& format, const std::string& encoder) {
        const AVCodec* codec = FindCodec(format, encoder);
        if (!codec || codec->type != AVMEDIA_TYPE_VIDEO) {
            const std::string wanted = encoder.empty() ? std::string(format.defaultEncoder) : encoder;
            return "FFmpeg has no video encoder '" + wanted + "' for " + format.codec + " (" + FFmpegVersions() +
                   "); install an FFmpeg built with it, or write another format";
        }
        if (!av_guess_format(format.muxer, nullptr, nullptr)) {
            return "FFmpeg has no '" + std::string(format.muxer) + "' muxer (" + FFmpegVersions() + ")";
        }
        return {};
    }

    struct VideoEncoder::State {
        PendingFile* file = nullptr;
        Status writeStatus;  // the first failed write's, else success
        AVFormatContext* format = nullptr;
        AVIOContext* io = nullptr;
        AVCodecContext* codec = nullptr;
        AVStream* stream = nullptr;
        SwsContext* scaler = nullptr;
        AVFrame* frame = nullptr;
        AVPacket* packet = nullptr;
        int width = 0;
        int height = 0;

        ~State() {
            av_packet_free(&packet);
            av_frame_free(&frame);
            sws_freeContext(scaler);
            avcodec_free_context(&codec);
            if (format) {
                avformat_free_context(format);
            }
            if (io) {
                av_freep(&io->buffer);
                avio_context_free(&io);
            }
        }

        // The muxer's writes go through PendingFile::Write (all bytes or its message, naming the
        // file and the reason; the temporary is removed on failure). The first failure is kept.
        static int Write(void* opaque, WriteData data, int size) {
            auto* self = static_cast<State*>(opaque);
            if (!self->writeStatus) {
                return AVERROR(EIO);
            }
            self->writeStatus = self->file->Write(data, static_cast<std::size_t>(size));
            return self->writeStatus ? size : AVERROR(EIO);
        }

        static std::int64_t Seek(void* opaque, std::int64_t offset, int whence) {
            auto* self = static_cast<State*>(opaque);
            const int fd = self->file->Descriptor();
            if (whence & AVSEEK_SIZE) {
                struct stat st {};
                return ::fstat(fd, &st) == 0 ? static_cast<std::int64_t>(st.st_size) : AVERROR(errno);
            }
            const off_t at = ::lseek(fd, static_cast<off_t>(offset), whence & ~AVSEEK_FORCE);
            return at < 0 ? AVERROR(errno) : static_cast<std::int64_t>(at);
        }

        // The message of a libav call that failed: a failed write's own message when there was one.
        Status Error(const std::string& what, int code, Failure& failure) const {
            if (!writeStatus) {
                failure = Failure::Write;
                return writeStatus;
            }
            return Status::Error(file->Shown() + ": " + what + ": " + AvError(code));
        }
    };

    VideoEncoder::VideoEncoder() : state(std::make_unique<State>()) {}
    VideoEncoder::~VideoEncoder() = default;

    Status VideoEncoder::Open(PendingFile& file, const VideoFormat& format, const VideoSettings& settings,
                              std::unique_ptr<VideoEncoder>& out, Failure& failure) {
        failure = Failure::EncoderSetup;
        av_log_set_level(AV_LOG_ERROR);
        std::unique_ptr<VideoEncoder> video(new VideoEncoder());
        State& s = *video->state;
        s.file = &file;
        s.width = settings.width;
        s.height = settings.height;

        if (const std::string why = FindVideoEncoder(format, settings.encoder); !why.empty()) {
            failure = Failure::NoEncoder;
            return Status::Error(file.Shown() + ": " + why);
        }
        const AVCodec* codec = FindCodec(format, settings.encoder);
        const AVOutputFormat* muxer = av_guess_format(format.muxer, nullptr, nullptr);
        video->encoderName = codec->name;

        AVPixelFormat pixels = format.evenSize ? AV_PIX_FMT_YUV420P : AV_PIX_FMT_RGB8;
        if (const AVPixelFormat* supported = codec->pix_fmts) {
            bool found = false;
            for (const AVPixelFormat* p = supported; *p != AV_PIX_FMT_NONE; ++p) {
                found = found || *p == pixels;
            }
            if (!found) {
                return Status::Error(file.Shown() + ": encoder '" + codec->name + "' cannot take " +
                                     av_get_pix_fmt_name(pixels) + " frames");
            }
        }

        if (const int r = avformat_alloc_output_context2(&s.format, muxer, nullptr, nullptr); r < 0) {
            return s.Error("cannot set up the muxer", r, failure);
        }
        s.codec = avcodec_alloc_context3(codec);
        s.codec->width = settings.width;
        s.codec->height = settings.height;
        s.codec->time_base = AVRational{1, settings.fps};
        s.codec->framerate = AVRational{settings.fps, 1};
        s.codec->pix_fmt = pixels;
        s.codec->gop_size = settings.fps * 2;
        if (format.evenSize) {
            s.codec->color_range = AVCOL_RANGE_MPEG;
            s.codec->colorspace = AVCOL_SPC_SMPTE170M;  // swscale's default matrix, BT.601
            s.codec->color_primaries = AVCOL_PRI_SMPTE170M;
            s.codec->color_trc = AVCOL_TRC_SMPTE170M;
        }
        if (s.format->oformat->flags & AVFMT_GLOBALHEADER) {
            s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        }
        AVDictionary* options = nullptr;
        if (std::strcmp(codec->name, "libx264") == 0) {
            av_dict_set(&options, "preset", "veryfast", 0);
            av_dict_set(&options, "crf", "12", 0);
        } else if (std::strcmp(codec->name, "libvpx-vp9") == 0) {
            av_dict_set(&options, "deadline", "realtime", 0);
            av_dict_set(&options, "cpu-used", "8", 0);
            av_dict_set(&options, "crf", "30", 0);
            av_dict_set(&options, "b", "0", 0);
            av_dict_set(&options, "row-mt", "1", 0);
        }
        const int opened = avcodec_open2(s.codec, codec, &options);
        av_dict_free(&options);
        if (opened < 0) {
            return s.Error(std::string("encoder '") + codec->name + "' refused " + std::to_string(settings.width) + "x" +
                               std::to_string(settings.height) + " at " + std::to_string(settings.fps) + " fps",
                           opened, failure);
        }
        s.stream = avformat_new_stream(s.format, nullptr);
        if (!s.stream) {
            return Status::Error(file.Shown() + ": cannot add a video stream");
        }
        s.stream->time_base = s.codec->time_base;
        if (const int r = avcodec_parameters_from_context(s.stream->codecpar, s.codec); r < 0) {
            return s.Error("cannot describe the stream", r, failure);
        }

        constexpr int bufferSize = 1 << 16;
        auto* buffer = static_cast<unsigned char*>(av_malloc(bufferSize));
        s.io = avio_alloc_context(buffer, bufferSize, 1, &s, nullptr, &State::Write, &State::Seek);
        if (!s.io) {
            av_free(buffer);
            return Status::Error(file.Shown() + ": out of memory for the video's output buffer");
        }
        s.format->pb = s.io;
        s.format->flags |= AVFMT_FLAG_CUSTOM_IO;
        if (const int r = avformat_write_header(s.format, nullptr); r < 0) {
            return s.Error("cannot write the video header", r, failure);
        }

        s.scaler = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGBA, settings.width, settings.height,
                                  pixels, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP | (format.evenSize ? 0 : SWS_ERROR_DIFFUSION),
                                  nullptr, nullptr, nullptr);
        s.frame = av_frame_alloc();
        s.packet = av_packet_alloc();
        if (!s.scaler || !s.frame || !s.packet) {
            return Status::Error(file.Shown() + ": cannot set up the RGBA conversion");
        }
        s.frame->format = pixels;
        s.frame->width = settings.width;
        s.frame->height = settings.height;
        if (const int r = av_frame_get_buffer(s.frame, 0); r < 0) {
            return s.Error("cannot allocate a frame", r, failure);
        }
        failure = Failure::None;
        out = std::move(video);
        return Status::Ok();
    }

    Status VideoEncoder::AddFrame(const Image& image, std::int64_t periods) {
        State& s = *state;
        if (image.width != s.width || image.height != s.height) {
            return Status::Error(s.file->Shown() + ": frame is " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + ", the video " + std::to_string(s.width) + "x" +
                                 std::to_string(s.height));
        }
        Failure failure = Failure::None;
        if (const int r = av_frame_make_writable(s.frame); r < 0) {
            return s.Error("cannot reuse the frame", r, failure);
        }
        const std::uint8_t* source[1] = {image.rgba.data()};
        const int stride[1] = {static_cast<int>(image.RowBytes())};
        sws_scale(s.scaler, source, stride, 0, s.height, s.frame->data, s.frame->linesize);
        periods = std::max<std::int64_t>(periods, 1);
        s.frame->pts = nextPts;
        if (const int r = avcodec_send_frame(s.codec, s.frame); r < 0) {
            return s.Error("cannot encode frame " + std::to_string(frames), r, failure);
        }
        periodsAt[nextPts] = periods;
        nextPts += periods;
        ++frames;
        return Drain(false);
    }

    Status VideoEncoder::Drain(bool flushing) {
        State& s = *state;
        Failure failure = Failure::None;
        while (true) {
            const int r = avcodec_receive_packet(s.codec, s.packet);
            if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) {
                return Status::Ok();
            }
            if (r < 0) {
                return s.Error("the encoder failed", r, failure);
            }
            if (const auto it = periodsAt.find(s.packet->pts); it != periodsAt.end()) {
                s.packet->duration = it->second;  // a held frame lasts until the next one starts
                periodsAt.erase(it);
            }
            av_packet_rescale_ts(s.packet, s.codec->time_base, s.stream->time_base);
            s.packet->stream_index = s.stream->index;
            if (const int w = av_interleaved_write_frame(s.format, s.packet); w < 0) {
                return s.Error("cannot write a packet", w, failure);
            }
        }
    }

    Status VideoEncoder::Finish() {
        State& s = *state;
        Failure failure = Failure::None;
        if (const int r = avcodec_send_frame(s.codec, nullptr); r < 0) {
            return s.Error("cannot flush the encoder", r, failure);
        }
        if (Status d = Drain(true); !d) {
            return d;
        }
        if (const int r = av_write_trailer(s.format); r < 0) {
            return s.Error("cannot write the video trailer", r, failure);
        }
        avio_flush(s.io);
        if (!s.writeStatus || s.io->error < 0) {
            return s.Error("cannot write the video", s.io->error, failure);
        }
        return Status::Ok();
    }
}
