ncl_add_test_area(ScriptTests
    KeyboardTests.cpp
    MouseTests.cpp
    InputNamesTests.cpp
    ScriptLexerTests.cpp
    ScriptParserTests.cpp
    ScriptHostileInputTests.cpp
    ScriptRunnerTests.cpp
)
target_link_libraries(ScriptTests PRIVATE CSC8503Script)
