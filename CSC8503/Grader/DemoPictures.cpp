#include "DemoPictures.h"

#include "Oracle.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace NCL::CSC8503::Grader {
    namespace {
        // Runs `argv` with stdout and stderr to `logPath`; "" when it exits 0, else what happened.
        std::string RunLimited(const std::vector<std::string>& argv, const std::string& logPath, double wallSeconds) {
            std::fflush(nullptr);
            const pid_t pid = ::fork();
            if (pid < 0) return "fork failed";
            if (pid == 0) {
                const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                if (log >= 0) {
                    ::dup2(log, 1);
                    ::dup2(log, 2);
                }
                const int devnull = ::open("/dev/null", O_RDONLY);
                if (devnull >= 0) ::dup2(devnull, 0);
                std::vector<char*> args;
                for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
                args.push_back(nullptr);
                ::execv(args[0], args.data());
                ::_exit(127);
            }
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wallSeconds);
            int status = 0;
            for (;;) {
                const pid_t r = ::waitpid(pid, &status, WNOHANG);
                if (r == pid) break;
                if (std::chrono::steady_clock::now() > deadline) {
                    ::kill(pid, SIGKILL);
                    ::waitpid(pid, &status, 0);
                    return "stopped after " + std::to_string(static_cast<int>(wallSeconds)) + " s (a loop in the code?)";
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status)) + " (a crash)";
            if (WEXITSTATUS(status) == 127) return "could not be started";
            if (WEXITSTATUS(status) != 0) return "exited with code " + std::to_string(WEXITSTATUS(status));
            return "";
        }

        std::vector<ClickPair::Answer> MouseRays(const std::string& eventsPath) {
            std::vector<ClickPair::Answer> out;
            std::ifstream in(eventsPath);
            std::string line;
            while (std::getline(in, line)) {
                const nlohmann::json e = nlohmann::json::parse(line, nullptr, false);
                if (!e.is_object() || e.value("source", "") != "mouse") continue;
                ClickPair::Answer a;
                a.present = true;
                const auto hit = e.find("hit");
                if (hit != e.end() && hit->is_object()) {
                    a.object = hit->value("object", "?");
                    a.distance = hit->value("distance", 0.0);
                    const auto p = hit->find("point");
                    if (p != hit->end() && p->is_array() && p->size() == 3) {
                        for (int i = 0; i < 3; ++i) a.point[i] = (*p)[i].is_number() ? (*p)[i].get<double>() : 0.0;
                    }
                }
                out.push_back(a);
            }
            return out;
        }
    }

    Pictures MakePictures(const PictureRun& run) {
        Pictures p;
        // The script: its window and each click with the screenshot after it.
        std::ifstream script(run.script);
        std::string line;
        int number = 0;
        p.width = 1280;
        p.height = 720;
        while (std::getline(script, line)) {
            ++number;
            std::istringstream words(line.substr(0, line.find('#')));
            std::string cmd;
            words >> cmd;
            if (cmd == "window") {
                words >> p.width >> p.height;
            } else if (cmd == "click") {
                ClickPair c;
                std::string button;
                words >> button >> c.x >> c.y;
                c.line = number;
                p.clicks.push_back(c);
            } else if (cmd == "screenshot" && !p.clicks.empty() && p.clicks.back().screenshot.empty()) {
                words >> p.clicks.back().screenshot;
            }
        }
        Oracle::Camera cam;
        {
            std::ifstream scene(run.sceneFile);
            const nlohmann::json s = nlohmann::json::parse(scene, nullptr, false);
            if (s.is_object() && s.contains("camera")) {
                const nlohmann::json& c = s["camera"];
                const auto pos = c.value("position", std::vector<double>{0, 0, 0});
                if (pos.size() == 3) cam.position = {pos[0], pos[1], pos[2]};
                cam.pitch = c.value("pitch", 0.0);
                cam.yaw = c.value("yaw", 0.0);
                cam.fov = c.value("fov", 45.0);
                cam.nearPlane = c.value("near", 1.0);
                cam.farPlane = c.value("far", 100.0);
            }
        }

        const std::string folders[2] = {p.studentFolder, p.referenceFolder};
        const std::string demos[2] = {run.studentDemo, run.referenceDemo};
        std::vector<ClickPair::Answer> answers[2];
        for (int k = 0; k < 2; ++k) {
            const std::string dir = run.outDir + "/" + folders[k];
            const std::string why = RunLimited({demos[k], run.script, "--out", dir, "--report"}, run.outDir + "/" + folders[k] + ".log",
                                               run.wallSeconds);
            if (!why.empty()) {
                p.problem += (p.problem.empty() ? "" : " ") + std::string(k == 0 ? "Your" : "The reference") +
                             " demo " + why + " (see " + folders[k] + ".log).";
            }
            answers[k] = MouseRays(dir + "/events.jsonl");
        }
        for (std::size_t i = 0; i < p.clicks.size(); ++i) {
            ClickPair& c = p.clicks[i];
            for (int k = 0; k < 2; ++k) {
                ClickPair::Answer& a = k == 0 ? c.student : c.reference;
                if (i < answers[k].size()) a = answers[k][i];
                if (a.present && !a.object.empty()) {
                    a.onScreen = Oracle::Project(cam, p.width, p.height, {a.point[0], a.point[1], a.point[2]}, a.px, a.py) &&
                                 a.px >= 0 && a.py >= 0 && a.px <= p.width && a.py <= p.height;
                }
            }
        }
        return p;
    }
}
