# Everything GL: headless contexts (EGL device, EGL surfaceless, OSMesa), the GL function table,
# the off-screen framebuffer and PNG output. libEGL and libOSMesa are opened with dlopen at run
# time, never linked (see HeadlessContext.h); only zlib and libdl are linked.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(NCL_STB QUIET stb)
endif()
find_path(NCL_STB_INCLUDE_DIR stb_image_write.h
    HINTS ${NCL_STB_INCLUDE_DIRS} PATH_SUFFIXES stb
    DOC "Directory holding stb_image_write.h (Debian: libstb-dev)")
find_path(NCL_GLCOREARB_INCLUDE_DIR GL/glcorearb.h DOC "Directory holding GL/glcorearb.h (Debian: libgl-dev)")
find_path(NCL_EGL_INCLUDE_DIR EGL/eglext.h DOC "Directory holding EGL/eglext.h (Debian: libegl-dev)")
foreach(var NCL_STB_INCLUDE_DIR NCL_GLCOREARB_INCLUDE_DIR NCL_EGL_INCLUDE_DIR)
    if(NOT ${var})
        message(FATAL_ERROR "OpenGLRendering: ${var} not found (install libstb-dev, libgl-dev, libegl-dev)")
    endif()
endforeach()

add_library(OpenGLRendering STATIC
    AtomicFile.cpp
    EGLHeadlessContext.cpp
    GLFunctions.cpp
    HeadlessContext.cpp
    Image.cpp
    ImageReader.cpp
    OffscreenFramebuffer.cpp
    OGLRenderer.cpp
    OGLShader.cpp
    OSMesaHeadlessContext.cpp
    SharedLibrary.cpp
    PNGWriter.cpp
)
target_include_directories(OpenGLRendering PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(OpenGLRendering SYSTEM PUBLIC
    ${NCL_STB_INCLUDE_DIR} ${NCL_GLCOREARB_INCLUDE_DIR} ${NCL_EGL_INCLUDE_DIR})
target_link_libraries(OpenGLRendering PUBLIC ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS} PRIVATE ncl_warnings)

# Encode speed of our PNG settings against stb's defaults on the same 1280x720 frame.
add_executable(png-encode-bench tools/png_bench.cpp tools/StbDefaultEncoder.cpp)
target_link_libraries(png-encode-bench PRIVATE OpenGLRendering ncl_warnings)

# Clears, draws a triangle and writes a PNG through each backend (see tools/gl_smoke.cpp).
add_executable(gl-smoke tools/gl_smoke.cpp)
target_link_libraries(gl-smoke PRIVATE OpenGLRendering ncl_warnings)
