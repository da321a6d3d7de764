# GL-free file output and input: atomic file writes, the RGBA image type, PNG encoding (zlib +
# stb_image_write) and image reading (stb_image), and the Status they report with. No GL header
# and no GL library: the demo's logs and the fuzzers use it without a context.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(NCL_STB QUIET stb)
endif()
find_path(NCL_STB_INCLUDE_DIR stb_image_write.h
    HINTS ${NCL_STB_INCLUDE_DIRS} PATH_SUFFIXES stb
    DOC "Directory holding stb_image_write.h (Debian: libstb-dev)")
if(NOT NCL_STB_INCLUDE_DIR)
    message(FATAL_ERROR "FileIO: NCL_STB_INCLUDE_DIR not found (install libstb-dev)")
endif()

add_library(NCLFileIO STATIC
    AtomicFile.cpp
    Image.cpp
    ImageReader.cpp
    InputFile.cpp
    OutputFolder.cpp
    PendingFile.cpp
    ImageCompare.cpp
    PNGWriter.cpp
)
target_include_directories(NCLFileIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(NCLFileIO SYSTEM PUBLIC ${NCL_STB_INCLUDE_DIR})
target_link_libraries(NCLFileIO PUBLIC ZLIB::ZLIB Threads::Threads PRIVATE ncl_warnings)
