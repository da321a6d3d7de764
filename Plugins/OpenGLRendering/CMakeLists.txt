# Everything GL: headless contexts (EGL device, EGL surfaceless, OSMesa), the GL function table
# and the off-screen framebuffer; images and PNG output come from FileIO (GL-free). libEGL and
# libOSMesa are opened with dlopen at run time, never linked (see HeadlessContext.h); only libdl
# (and FileIO's zlib) are linked.
find_package(Threads REQUIRED)
find_path(NCL_GLCOREARB_INCLUDE_DIR GL/glcorearb.h DOC "Directory holding GL/glcorearb.h (Debian: libgl-dev)")
find_path(NCL_EGL_INCLUDE_DIR EGL/eglext.h DOC "Directory holding EGL/eglext.h (Debian: libegl-dev)")
foreach(var NCL_GLCOREARB_INCLUDE_DIR NCL_EGL_INCLUDE_DIR)
    if(NOT ${var})
        message(FATAL_ERROR "OpenGLRendering: ${var} not found (install libgl-dev, libegl-dev)")
    endif()
endforeach()

add_library(OpenGLRendering STATIC
    EGLHeadlessContext.cpp
    GLFunctions.cpp
    HeadlessContext.cpp
    OffscreenFramebuffer.cpp
    OGLRenderer.cpp
    OGLShader.cpp
    OSMesaHeadlessContext.cpp
    SharedLibrary.cpp
)
target_include_directories(OpenGLRendering PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(OpenGLRendering SYSTEM PUBLIC
    ${NCL_GLCOREARB_INCLUDE_DIR} ${NCL_EGL_INCLUDE_DIR})
target_link_libraries(OpenGLRendering PUBLIC NCLFileIO Threads::Threads ${CMAKE_DL_LIBS} PRIVATE ncl_warnings)

# Encode speed of our PNG settings against stb's defaults on the same 1280x720 frame.
add_executable(png-encode-bench tools/png_bench.cpp tools/StbDefaultEncoder.cpp)
target_link_libraries(png-encode-bench PRIVATE OpenGLRendering ncl_warnings)

# Clears, draws a triangle and writes a PNG through each backend (see tools/gl_smoke.cpp).
add_executable(gl-smoke tools/gl_smoke.cpp)
target_link_libraries(gl-smoke PRIVATE OpenGLRendering ncl_warnings)

# The scene-drawing layer over this library (meshes, textures): OGLScene.
add_subdirectory(Scene)
