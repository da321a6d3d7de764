#include "VideoDecode.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <limits>
#include <memory>

namespace VideoDecode {
    Decoded DecodeVideo(const std::string& path) {
        Decoded d;
        AVFormatContext* format = nullptr;
        if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) {
            d.error = path + ": cannot open";
            return d;
        }
        std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> formatOwner(
            format, [](AVFormatContext* f) { avformat_close_input(&f); });
        if (avformat_find_stream_info(format, nullptr) < 0) {
            d.error = path + ": no stream info";
            return d;
        }
        const AVCodec* codec = nullptr;
        const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
        if (index < 0 || !codec) {
            d.error = path + ": no video stream";
            return d;
        }
        AVStream* stream = format->streams[index];
        d.codec = codec->name;
        d.fps = av_q2d(stream->r_frame_rate);
        AVCodecContext* context = avcodec_alloc_context3(codec);
        std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> contextOwner(
            context, [](AVCodecContext* c) { avcodec_free_context(&c); });
        avcodec_parameters_to_context(context, stream->codecpar);
        if (avcodec_open2(context, codec, nullptr) < 0) {
            d.error = path + ": cannot open the decoder";
            return d;
        }
        d.width = context->width;
        d.height = context->height;
        AVPacket* packet = av_packet_alloc();
        AVFrame* frame = av_frame_alloc();
        SwsContext* scaler = nullptr;
        auto receive = [&]() {
            while (avcodec_receive_frame(context, frame) == 0) {
                scaler = sws_getCachedContext(scaler, frame->width, frame->height,
                                              static_cast<AVPixelFormat>(frame->format), frame->width, frame->height,
                                              AV_PIX_FMT_RGBA, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr,
                                              nullptr);
                NCL::Rendering::Image image(frame->width, frame->height);
                std::uint8_t* planes[1] = {image.rgba.data()};
                const int strides[1] = {static_cast<int>(image.RowBytes())};
                sws_scale(scaler, frame->data, frame->linesize, 0, frame->height, planes, strides);
                d.frames.push_back(std::move(image));
                d.seconds.push_back(static_cast<double>(frame->best_effort_timestamp) * av_q2d(stream->time_base));
            }
        };
        while (av_read_frame(format, packet) >= 0) {
            if (packet->stream_index == index && avcodec_send_packet(context, packet) >= 0) {
                receive();
            }
            av_packet_unref(packet);
        }
        avcodec_send_packet(context, nullptr);
        receive();
        sws_freeContext(scaler);
        av_frame_free(&frame);
        av_packet_free(&packet);
        return d;
    }

    double Psnr(const NCL::Rendering::Image& a, const NCL::Rendering::Image& b) {
        if (a.width != b.width || a.height != b.height || a.rgba.empty()) {
            return 0.0;
        }
        double sum = 0.0;
        for (std::size_t i = 0; i < a.rgba.size(); ++i) {
            if (i % 4 == 3) continue;
            const double diff = static_cast<double>(a.rgba[i]) - static_cast<double>(b.rgba[i]);
            sum += diff * diff;
        }
        const double mse = sum / (static_cast<double>(a.rgba.size()) * 0.75);
        return mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    }
}
