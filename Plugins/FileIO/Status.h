#pragma once
#include <string>
#include <utility>

namespace NCL::Rendering {
    // The outcome of a runtime operation that can fail for reasons outside the program (no GL
    // driver, a full disk, a shader with a typo). Success carries no message; failure carries one
    // line (or a few) that names the place: a backend, a path, a file and line. Never an assert.
    class [[nodiscard]] Status {
    public:
        Status() = default;  // success
        static Status Ok() { return Status(); }
        static Status Error(std::string message) { return Status(std::move(message), false); }

        bool IsOk() const { return ok; }
        explicit operator bool() const { return ok; }
        const std::string& Message() const { return message; }

    private:
        Status(std::string message, bool ok) : message(std::move(message)), ok(ok) {}

        std::string message;
        bool ok = true;
    };
}
