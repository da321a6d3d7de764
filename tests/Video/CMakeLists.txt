# Video output (--video): frames encoded by Plugins/Video, decoded here with the same FFmpeg
# libraries (libavformat, libavcodec, libswscale):
#   VideoEncoderTests  the encoder alone: synthetic frames in, the same frames out (count, size,
#                      PSNR), wrong sizes refused, nothing at the name until the file is committed;
#   VideoDemoTests     the demo's --video of tests/report/report-run.txt in .mp4, .webm and .gif:
#                      frame count = the run's frames, size = the window, each screenshot against
#                      its decoded frame (PSNR >= 35 dB for H.264 and VP9).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
ncl_add_test_area(VideoTests VideoDecode.cpp VideoEncoderTests.cpp VideoDemoTests.cpp)
target_link_libraries(VideoTests PRIVATE NCLVideo NCLFileIO PkgConfig::TEST_FFMPEG)
if(TARGET csc8503-demo)
    target_compile_definitions(VideoTests PRIVATE NCL_DEMO_EXE="$<TARGET_FILE:csc8503-demo>"
        NCL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NCL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
endif()
