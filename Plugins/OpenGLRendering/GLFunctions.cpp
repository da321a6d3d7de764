#include "GLFunctions.h"

#include <string>

namespace NCL::Rendering {
    Status GLFunctions::Load(GLProcResolver resolve, void* user) {
        std::string missing;
        // A function pointer converts from void* only through reinterpret_cast (POSIX guarantees
        // the representation; dlsym and eglGetProcAddress rely on it).
#define NCL_GL_LOAD_REQUIRED(type, name)                               \
        name = reinterpret_cast<type>(resolve(#name, user));           \
        if (name == nullptr) { missing += missing.empty() ? #name : ", " #name; }
#define NCL_GL_LOAD_OPTIONAL(type, name) name = reinterpret_cast<type>(resolve(#name, user));
        NCL_GL_REQUIRED_FUNCTIONS(NCL_GL_LOAD_REQUIRED)
        NCL_GL_OPTIONAL_FUNCTIONS(NCL_GL_LOAD_OPTIONAL)
#undef NCL_GL_LOAD_REQUIRED
#undef NCL_GL_LOAD_OPTIONAL
        if (!missing.empty()) {
            return Status::Error("missing GL functions: " + missing);
        }
        return Status::Ok();
    }

    int GLFunctions::RequiredCount() {
        int count = 0;
#define NCL_GL_COUNT(type, name) ++count;
        NCL_GL_REQUIRED_FUNCTIONS(NCL_GL_COUNT)
#undef NCL_GL_COUNT
        return count;
    }
}
