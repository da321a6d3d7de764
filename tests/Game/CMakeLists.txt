if(NOT TARGET GameTechRenderer)
    return()
endif()
# The game and demo tests need the demo library (TutorialGame, RunDemo, the script runner).
set(game_demo_tests)
if(TARGET CSC8503Demo)
    set(game_demo_tests
        TutorialGameTests.cpp
        TutorialGameFurtherWorkTests.cpp
        DemoRunTests.cpp
        DemoGoldenTests.cpp
        ScriptDistanceTests.cpp
    )
endif()
ncl_add_test_area(GameTests
    BackendConsistencyTests.cpp
    GoldenCompareTests.cpp
    GoldenImageTests.cpp
    GoldenPairTests.cpp
    MeshGenerationTests.cpp
    PickMapTests.cpp
    ShaderErrorTests.cpp
    ${game_demo_tests}
)
target_link_libraries(GameTests PRIVATE GameTechRenderer)
target_compile_definitions(GameTests PRIVATE
    NCL_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
    NCL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    NCL_TEST_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/tests/Scripts")

# The golden suite again on Mesa's softpipe, a second software driver with no MSAA (GL_MAX_SAMPLES
# 1): the pictures must pass GoldenCompare.h's per-region tolerance for other drivers and every
# region check of GoldenRegions.h. GoldenDriver checks that softpipe is what drew; a skip fails.
add_test(NAME GoldenSoftpipe
         COMMAND GameTests "--gtest_filter=GoldenDriver.*:GoldenImage.*:GoldenCompare.*:GoldenPairs.*:DemoGolden.*")
set_tests_properties(GoldenSoftpipe PROPERTIES
    ENVIRONMENT "GALLIUM_DRIVER=softpipe;NCL_EXPECT_GL_DRIVER=softpipe"
    FAIL_REGULAR_EXPRESSION "\\[  SKIPPED \\]|\\] 0 tests from"
    TIMEOUT 300)

if(NOT TARGET CSC8503Demo)
    return()
endif()
target_link_libraries(GameTests PRIVATE CSC8503Demo)

# The scripts of tests/Scripts/ through the real executable: exit 0 means every `expect` held.
set(demo_scripts ${CMAKE_CURRENT_SOURCE_DIR}/../Scripts)
set(demo_out ${CMAKE_CURRENT_BINARY_DIR}/script-out)
foreach(name layers sight camera-keys lock golden)
    add_test(NAME DemoScript.${name}
             COMMAND $<TARGET_FILE:csc8503-demo> ${demo_scripts}/${name}.txt --out ${demo_out}/${name} --size 640x360)
    set_tests_properties(DemoScript.${name} PROPERTIES TIMEOUT 60)
endforeach()

# Exact exit codes (and what a run leaves behind) through RunDemoExpecting.cmake.
function(ncl_add_demo_exit_test name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "CODE;STDERR;STDOUT;RAYS;OUT;NO_DIR" "ARGS;ENVIRONMENT;FILES")
    list(JOIN arg_ARGS "|" joined)
    set(defs -DDEMO=$<TARGET_FILE:csc8503-demo> "-DARGS=${joined}" -DEXPECT_CODE=${arg_CODE} -DSKIP_CODE=3)
    if(DEFINED arg_STDERR)
        list(APPEND defs "-DEXPECT_STDERR=${arg_STDERR}")
    endif()
    if(DEFINED arg_STDOUT)
        list(APPEND defs "-DEXPECT_STDOUT=${arg_STDOUT}")
    endif()
    if(DEFINED arg_FILES)
        list(JOIN arg_FILES "|" files)
        list(APPEND defs "-DEXPECT_FILES=${files}")
    endif()
    if(DEFINED arg_RAYS)
        list(APPEND defs -DEXPECT_RAYS=${arg_RAYS} -DOUT=${arg_OUT})
    endif()
    if(DEFINED arg_NO_DIR)
        list(APPEND defs -DEXPECT_NO_DIR=${arg_NO_DIR})
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunDemoExpecting.cmake)
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "NCL_TEST_SKIPPED" TIMEOUT 60)
    if(DEFINED arg_ENVIRONMENT)
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
    endif()
endfunction()

# One click, one ray: events.jsonl of one-ray-per-click.txt has exactly its 2 clicks.
ncl_add_demo_exit_test(DemoScript.one-ray-per-click CODE 0 RAYS 2 OUT ${demo_out}/one-ray-per-click
    ARGS ${demo_scripts}/one-ray-per-click.txt --out ${demo_out}/one-ray-per-click --size 640x360)
ncl_add_demo_exit_test(DemoExit.ExpectFailed_Is1 CODE 1
    STDERR "expect-fails\\.txt:8:1: expectation failed: selected 'cube-0-4'"
    ARGS ${demo_scripts}/errors/expect-fails.txt --out ${demo_out}/expect-fails --size 640x360)
ncl_add_demo_exit_test(DemoExit.ScriptTypo_Is2_WritesNothing CODE 2 NO_DIR ${demo_out}/typo
    STDERR "typo\\.txt:6:1: unknown command 'clik' \\(did you mean 'click'\\?\\)"
    ARGS ${demo_scripts}/errors/typo.txt --out ${demo_out}/typo --size 640x360)
ncl_add_demo_exit_test(DemoExit.UnknownGlName_Is2 CODE 2 NO_DIR ${demo_out}/gl-nope STDERR "nope"
    ARGS ${demo_scripts}/layers.txt --out ${demo_out}/gl-nope --gl nope)
ncl_add_demo_exit_test(DemoExit.NclGlNope_Is3 CODE 3 STDERR "NCL_GL='nope'" ENVIRONMENT NCL_GL=nope
    ARGS ${demo_scripts}/layers.txt --out ${demo_out}/ncl-gl-nope)
ncl_add_demo_exit_test(DemoExit.MissingAssets_Is3 CODE 3 STDERR "no-such-assets"
    ARGS ${demo_scripts}/layers.txt --out ${demo_out}/missing-assets --assets ${demo_out}/no-such-assets)
ncl_add_demo_exit_test(DemoExit.Help_Is0 CODE 0 ARGS --help)

# The demo on softpipe (GL_MAX_SAMPLES 1) with no --msaa: it draws without multisampling, says so
# once on stdout and in the JUnit properties, and every expect line of golden.txt holds; the
# pictures themselves are compared by DemoGolden.* under GoldenSoftpipe. An explicit --msaa 4
# stays an error. NCL_TEST_REQUIRE_GL: exit 3 (no context) fails here instead of skipping.
set(softpipe_env "GALLIUM_DRIVER=softpipe;NCL_TEST_REQUIRE_GL=1")
ncl_add_demo_exit_test(DemoSoftpipe.golden CODE 0 ENVIRONMENT ${softpipe_env}
    STDOUT "OpenGL: [^ ]+ softpipe.*MSAA: the GL driver's GL_MAX_SAMPLES is 1: drawing with no multisampling, not the default 4x"
    FILES ${demo_out}/softpipe-golden/junit.xml ${demo_out}/softpipe-golden/demo-sight.png
    ARGS ${demo_scripts}/golden.txt --out ${demo_out}/softpipe-golden --size 640x360 --junit junit.xml)
ncl_add_demo_exit_test(DemoSoftpipe.ExplicitMsaa4_Is3 CODE 3 ENVIRONMENT ${softpipe_env}
    STDERR "framebuffer with 4 samples: GL_MAX_SAMPLES is 1"
    ARGS ${demo_scripts}/golden.txt --out ${demo_out}/softpipe-msaa4 --size 640x360 --msaa 4)
