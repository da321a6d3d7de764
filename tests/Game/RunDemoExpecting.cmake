# Runs the demo executable and checks its exact exit code (CTest alone only knows zero/non-zero):
#   cmake -DDEMO=<exe> "-DARGS=<arg>|<arg>|..." -DEXPECT_CODE=<n>
#         [-DEXPECT_STDERR=<regex>] [-DEXPECT_RAYS=<n> -DOUT=<dir>] [-DEXPECT_NO_DIR=<dir>]
#         [-DSKIP_CODE=<n>] -P RunDemoExpecting.cmake
# EXPECT_RAYS counts the lines of <dir>/events.jsonl. EXPECT_NO_DIR must not exist afterwards
# (a rejected script writes nothing). When the exit code is SKIP_CODE (3: no GL backend here)
# the script prints "NCL_TEST_SKIPPED" for the test's SKIP_REGULAR_EXPRESSION, unless
# NCL_TEST_REQUIRE_GL is set, when it fails instead.
if(NOT DEFINED DEMO OR NOT DEFINED EXPECT_CODE)
    message(FATAL_ERROR "RunDemoExpecting.cmake needs -DDEMO and -DEXPECT_CODE")
endif()
string(REPLACE "|" ";" args "${ARGS}")
if(DEFINED EXPECT_NO_DIR)
    file(REMOVE_RECURSE "${EXPECT_NO_DIR}")
endif()
if(DEFINED OUT)
    file(REMOVE_RECURSE "${OUT}")
endif()
execute_process(COMMAND "${DEMO}" ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
message("${err}")
if(DEFINED SKIP_CODE AND "${code}" STREQUAL "${SKIP_CODE}" AND NOT "${EXPECT_CODE}" STREQUAL "${SKIP_CODE}"
   AND "$ENV{NCL_TEST_REQUIRE_GL}" STREQUAL "")
    message("NCL_TEST_SKIPPED: the demo exited with ${code} (no GL backend here?)")
    return()
endif()
if(NOT "${code}" STREQUAL "${EXPECT_CODE}")
    message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
    message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'")
endif()
if(DEFINED EXPECT_RAYS)
    file(STRINGS "${OUT}/events.jsonl" lines)
    list(LENGTH lines n)
    if(NOT n EQUAL EXPECT_RAYS)
        message(FATAL_ERROR "${OUT}/events.jsonl has ${n} lines, expected ${EXPECT_RAYS}")
    endif()
endif()
if(DEFINED EXPECT_NO_DIR AND EXISTS "${EXPECT_NO_DIR}")
    message(FATAL_ERROR "${EXPECT_NO_DIR} was created")
endif()
