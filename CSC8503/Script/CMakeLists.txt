# The demo script language: parser and frame runner.
add_library(CSC8503Script STATIC
    ScriptArguments.cpp
    ScriptCommand.cpp
    ScriptLexer.cpp
    ScriptLineParser.cpp
    ScriptLoad.cpp
    ScriptOutputNames.cpp
    ScriptRunner.cpp
)
target_include_directories(CSC8503Script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Script PUBLIC CSC8503Common PRIVATE CSC8503Text NCLFileIO ncl_warnings)
