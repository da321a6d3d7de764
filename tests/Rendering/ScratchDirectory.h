#pragma once
// A fresh directory under the system temporary directory for one test, removed afterwards.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ScratchDirectory {
    class Scratch {
    public:
        Scratch() {
            const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
            std::string name = std::string(test->test_suite_name()) + "." + test->name();
            for (char& c : name) {
                if (c == '/') {
                    c = '_';
                }
            }
            path = std::filesystem::temp_directory_path() / ("ncl-rendering-" + std::to_string(::getpid()) + "-" + name);
            std::filesystem::remove_all(path);
            std::filesystem::create_directories(path);
        }
        ~Scratch() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
        Scratch(const Scratch&) = delete;
        Scratch& operator=(const Scratch&) = delete;

        // Every entry in the directory, hidden ones included, by file name.
        std::vector<std::string> Entries() const {
            std::vector<std::string> names;
            for (const auto& entry : std::filesystem::directory_iterator(path)) {
                names.push_back(entry.path().filename().string());
            }
            return names;
        }

        std::filesystem::path path;
    };
}
