ncl_add_test_area(ScriptTests
    KeyboardTests.cpp
    MouseTests.cpp
    InputNamesTests.cpp
    ScriptLexerTests.cpp
    ScriptParserTests.cpp
    ScriptHostileInputTests.cpp
    ScriptRunnerTests.cpp
    ScriptLanguageReadmeTests.cpp
)
target_link_libraries(ScriptTests PRIVATE CSC8503Script)
target_compile_definitions(ScriptTests PRIVATE NCL_README_PATH="${PROJECT_SOURCE_DIR}/README.md")
