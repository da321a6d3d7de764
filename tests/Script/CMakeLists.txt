ncl_add_test_area(ScriptTests
    KeyboardTests.cpp
    MouseTests.cpp
    InputNamesTests.cpp
    ScriptLexerTests.cpp
    ScriptParserTests.cpp
    ScriptHostileInputTests.cpp
    ScriptRunnerTests.cpp
    ScriptLanguageDocTests.cpp
)
target_link_libraries(ScriptTests PRIVATE CSC8503Script)
target_compile_definitions(ScriptTests PRIVATE NCL_SCRIPT_DOC_PATH="${PROJECT_SOURCE_DIR}/docs/script-language.md")
