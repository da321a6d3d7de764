#include "SharedLibrary.h"

#include <dlfcn.h>

using namespace NCL::Rendering;

bool SharedLibrary::Open(const std::string& path, std::string& why) {
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* error = dlerror();
        why = error ? error : (path + ": dlopen failed");
        return false;
    }
    return true;
}

void* SharedLibrary::Symbol(const char* name) {
    void* p = handle ? dlsym(handle, name) : nullptr;
    if (!p) {
        missing += missing.empty() ? name : std::string(", ") + name;
    }
    return p;
}
