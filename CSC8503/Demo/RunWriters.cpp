#include "RunWriters.h"

#include "DemoMessages.h"
#include "JUnitReport.h"
#include "ReportPage.h"
#include "VideoFormat.h"

#include <unistd.h>


using namespace NCL::CSC8503;
using namespace NCL::Rendering;

std::vector<RunOutput> RunWriters::Planned() const {
    std::vector<RunOutput> planned;
    if (options.report) planned.push_back({ReportName, "--report"});
    if (!options.junit.empty()) planned.push_back({options.junit, "--junit"});
    if (!options.video.empty()) planned.push_back({options.video, "--video"});
    return planned;
}

std::optional<ExitCode> RunWriters::CheckVideo(int width, int height) const {
    if (options.video.empty()) {
        return std::nullopt;
    }
    const VideoFormat& format = *VideoFormatFor(options.video);  // ParseDemoOptions checked the extension
    if (const std::string why = CheckVideoSize(format, width, height); !why.empty()) {
        SayError("--video: '%s': %s\n", options.video.c_str(), why.c_str());
        return ExitCode::BadUsage;
    }
    if (const std::string why = FindVideoEncoder(format, options.videoEncoder); !why.empty()) {
        SayError("--video: '%s': %s\n", options.video.c_str(), why.c_str());
        return ExitCode::BadEnvironment;
    }
    return std::nullopt;
}

std::optional<ExitCode> RunWriters::OpenVideo(OutputFolder& out, int width, int height) {
    if (options.video.empty()) {
        return std::nullopt;
    }
    if (Status s = out.BeginFile(options.video, videoFile); !s) {
        SayError("--video: %s\n", s.Message().c_str());
        return ExitCode::IOFailure;
    }
    VideoSettings settings;
    settings.width = width;
    settings.height = height;
    settings.fps = options.videoFps;
    settings.encoder = options.videoEncoder;
    VideoEncoder::Failure failure = VideoEncoder::Failure::None;
    if (Status s = VideoEncoder::Open(videoFile, *VideoFormatFor(options.video), settings, video, failure); !s) {
        videoFile.Discard();
        SayError("--video: %s\n", s.Message().c_str());
        return failure == VideoEncoder::Failure::Write ? ExitCode::IOFailure : ExitCode::BadEnvironment;
    }
    record.video = options.video;
    return std::nullopt;
}

Status RunWriters::Finish(OutputFolder& out, std::vector<std::string>& written) {
    if (video) {
        if (Status s = video->Finish(); !s) {
            videoFile.Discard();
            return s;
        }
        if (Status s = videoFile.Commit(); !s) {
            return s;
        }
        written.push_back(options.video);
    }
    if (!options.junit.empty()) {
        char host[256] = {};
        if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
        const std::string xml = JUnitXml(record, out.Path().string(), host);
        if (Status s = out.WriteFile(options.junit, xml.data(), xml.size()); !s) {
            return s;
        }
        written.push_back(options.junit);
    }
    if (options.report) {
        const std::string html = ReportHtml(record);
        if (Status s = out.WriteFile(ReportName, html.data(), html.size()); !s) {
            return s;
        }
        written.push_back(ReportName);
    }
    return Status::Ok();
}
