#pragma once
// Opening a driver library at run time and reading its entry points, shared by the EGL and OSMesa
// backends. The library stays loaded for the life of the process: unloading a GL driver while its
// thread-local state or atexit handlers live is a known source of crashes at exit.
#include <string>
#include <type_traits>

namespace NCL::Rendering {
    class SharedLibrary {
    public:
        // dlopen(path, RTLD_NOW | RTLD_LOCAL). On failure returns false with dlerror()'s text in `why`.
        bool Open(const std::string& path, std::string& why);

        // Sets `slot` to the symbol `name`, or to null, adding the name to the missing list.
        template <typename F>
        void Resolve(F& slot, const char* name) {
            static_assert(std::is_pointer_v<F>);
            slot = reinterpret_cast<F>(Symbol(name));
        }

        // "a, b, c": every name Resolve did not find; empty when all were.
        const std::string& Missing() const { return missing; }

    private:
        void* Symbol(const char* name);

        void* handle = nullptr;
        std::string missing;
    };
}
