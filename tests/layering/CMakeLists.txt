# The layering check, tools/check_layers.py: the repository itself, docs/layout.md's table,
# and small fixture trees (fixtures/) each proving that one kind of break is found (tier, module
# rule, module or unit cycle, a standard-library random distribution). Each failure
# test checks the exit code and the message: expect_exit.py checks both, PASS_REGULAR_EXPRESSION
# repeats the message for CTest, and its "expect_exit: FAIL" line fails the test either way.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LAYERING_CHECK ${PROJECT_SOURCE_DIR}/tools/check_layers.py)
set(LAYERING_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

add_test(NAME Layering.Repository
    COMMAND ${Python3_EXECUTABLE} ${LAYERING_CHECK} --root ${PROJECT_SOURCE_DIR})
add_test(NAME Layering.LayoutDocMatches
    COMMAND ${Python3_EXECUTABLE} ${LAYERING_CHECK} --root ${PROJECT_SOURCE_DIR}
            --check-readme ${PROJECT_SOURCE_DIR}/docs/layout.md)

# layering_expect(<name> <exit code> <regex>... ARGS <check_layers.py arguments>...)
# Regexes must read the same to CMake and to Python: no ';', no '\', '.' for a parenthesis.
function(layering_expect name code)
    cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "ARGS")
    list(GET arg_UNPARSED_ARGUMENTS 0 message)
    add_test(NAME Layering.${name}
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/expect_exit.py
                ${code} ${arg_UNPARSED_ARGUMENTS} --
                ${Python3_EXECUTABLE} ${LAYERING_CHECK} ${arg_ARGS})
    set_tests_properties(Layering.${name} PROPERTIES
        PASS_REGULAR_EXPRESSION "${message}" FAIL_REGULAR_EXPRESSION "expect_exit: FAIL")
endfunction()

layering_expect(GoodFixturePasses 0 "layering: OK .11 modules, 14 edges. 14 units, 19 unit edges."
    ARGS --root ${LAYERING_FIXTURES}/good)
layering_expect(UpwardIncludeFails 1
    "CSC8503Common/Collision/Ray.h:3: tier Collision includes \"GameWorld.h\" from tier World .arrows point Maths <- Collision <- World <- Plugins <- CSC8503."
    "layering: FAILED .1 violations, 0 cycles."
    ARGS --root ${LAYERING_FIXTURES}/upward)
layering_expect(CycleFails 1
    "cycle: CSC8503/Game -> CSC8503/Renderer -> CSC8503/Game .via CSC8503/Game/TutorialGame.h:3 CSC8503/Renderer/GameTechRenderer.h:2."
    "unit cycle: CSC8503/Game/TutorialGame -> CSC8503/Renderer/GameTechRenderer -> CSC8503/Game/TutorialGame"
    "layering: FAILED .0 violations, 1 cycles, 1 unit cycles."
    ARGS --root ${LAYERING_FIXTURES}/cycle)
# Inside one module: OutputFolder.h includes PendingFile.h, PendingFile.cpp includes OutputFolder.h.
# Matrix3 and Matrix4 include each other too, from their sources: an allowed group (not reported);
# each .cpp includes its own header: one unit, no cycle.
layering_expect(UnitCycleFails 1
    "unit cycle: Plugins/FileIO/OutputFolder -> Plugins/FileIO/PendingFile -> Plugins/FileIO/OutputFolder .via Plugins/FileIO/OutputFolder.h:2 Plugins/FileIO/PendingFile.cpp:2."
    "layering: FAILED .0 violations, 0 cycles, 1 unit cycles."
    ARGS --root ${LAYERING_FIXTURES}/unitcycle)
# One use in the engine, one in a test; the names in a // and a /* */ comment are no use. The
# tree is written here, at configure time, with the names spelled in two parts, so that the
# repository itself names no distribution (the rule it proves holds for this file too).
set(dist_fixture ${CMAKE_CURRENT_BINARY_DIR}/fixtures/distribution)
set(d "_distri")
string(APPEND d "bution")
file(WRITE ${dist_fixture}/CSC8503Common/Maths/Random.h
    "#pragma once\n#include <random>\n// Named in a comment (std::normal${d}): not a use.\n"
    "inline int Digit(std::mt19937& g) { std::uniform_int${d}<int> d(0, 9); return d(g); }\n")
file(WRITE ${dist_fixture}/tests/Maths/RandomTests.cpp
    "#include <random>\n/* std::bernoulli${d} in a block comment: not a use. */\n"
    "float Gauss(std::mt19937& g) {\n    std::normal${d}<float> n(0.0f, 1.0f);\n    return n(g);\n}\n")
layering_expect(DistributionFails 1
    "CSC8503Common/Maths/Random.h:4: std::uniform_int${d}: its numbers differ between standard libraries. draw through CSC8503Common/Maths/Sampler.h"
    "tests/Maths/RandomTests.cpp:4: std::normal${d}: "
    "layering: FAILED .2 violations, 0 cycles, 0 unit cycles."
    ARGS --root ${dist_fixture})
layering_expect(AmbiguousFails 1
    "CSC8503/main.cpp:2: \"Vector3.h\" is ambiguous: matches CSC8503Common/Maths/Vector3.h and Plugins/OpenGLRendering/Vector3.h"
    "layering: FAILED .1 violations, 0 cycles."
    ARGS --root ${LAYERING_FIXTURES}/ambiguous)
layering_expect(PluginRuleFails 1
    "Plugins/FileIO/AtomicFile.cpp:1: module Plugins/FileIO includes \"OGLRenderer.h\" from module Plugins/OpenGLRendering .FileIO is GL-free."
    "Plugins/OpenGLRendering/OGLRenderer.cpp:2: module Plugins/OpenGLRendering includes \"Scene/OGLMesh.h\" from module Plugins/OpenGLRendering/Scene .Scene builds on OpenGLRendering."
    "layering: FAILED .2 violations, 0 cycles."
    ARGS --root ${LAYERING_FIXTURES}/pluginrule)
layering_expect(NoTierFails 1
    "CSC8503Common/Layers.h:1: file is in no tier folder"
    "layering: FAILED .1 violations, 0 cycles."
    ARGS --root ${LAYERING_FIXTURES}/notier)
layering_expect(FixtureReadmeMatches 0 "good/README.md: layering section is up to date"
    ARGS --root ${LAYERING_FIXTURES}/good --check-readme ${LAYERING_FIXTURES}/good/README.md)
layering_expect(StaleReadmeFails 1
    "good/README.stale.md: layering section differs from tools/check_layers.py --markdown"
    "[+][|] Collision [|] .CSC8503Common/Collision/. [|] Maths [|] 3 [|]"
    ARGS --root ${LAYERING_FIXTURES}/good --check-readme ${LAYERING_FIXTURES}/good/README.stale.md)
layering_expect(BadRootFails 2 "check_layers: .*/missing: not a directory"
    ARGS --root ${LAYERING_FIXTURES}/missing)
