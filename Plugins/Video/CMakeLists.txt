# GL-free video output: RGBA frames encoded with FFmpeg's own libraries (libavformat, libavcodec,
# libswscale, libavutil; Debian's libavformat-dev, libavcodec-dev, libswscale-dev), found with
# pkg-config, into a file of the output folder (Plugins/FileIO's PendingFile).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

add_library(NCLVideo STATIC
    VideoEncoder.cpp
    VideoFormat.cpp
)
target_include_directories(NCLVideo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(NCLVideo PUBLIC NCLFileIO PRIVATE PkgConfig::FFMPEG ncl_warnings)
