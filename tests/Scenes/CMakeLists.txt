# Scene files (--scene) and the scripts' picture checks:
#   SceneTests          the loader (every rule and limit), the shipped scenes, the round trip
#                       through the demo, expect image / pick / sees, --update-goldens;
#   Scene.SchemaValidates  every example scene against Assets/Scenes/scene.schema.json (python3-
#                       jsonschema), and every schema-expressible error file against it (rejected);
#   SceneError.*        each bad scene file through the real executable: exit 2, the place in the
#                       message, and no output folder;
#   DemoScript.scene-*  one script per shipped scene, expectations derived from the file's numbers.
if(NOT TARGET CSC8503Demo)
    return()
endif()
ncl_add_test_area(SceneTests SceneFileTests.cpp SceneLimitTests.cpp SceneDemoTests.cpp)
target_link_libraries(SceneTests PRIVATE CSC8503Demo GameTechRenderer)
target_compile_definitions(SceneTests PRIVATE
    NCL_SCENE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    NCL_TEST_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/tests/Scripts"
    NCL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# SceneDemo.UpdateGoldens_* again on Mesa's softpipe (GL_MAX_SAMPLES 1): the demo falls back to no
# multisampling by itself; the test checks that softpipe drew, and a skip fails.
add_test(NAME SceneDemoSoftpipe COMMAND SceneTests "--gtest_filter=SceneDemo.UpdateGoldens_*")
set_tests_properties(SceneDemoSoftpipe PROPERTIES
    ENVIRONMENT "GALLIUM_DRIVER=softpipe;NCL_EXPECT_GL_DRIVER=softpipe"
    FAIL_REGULAR_EXPRESSION "\\[  SKIPPED \\]|\\] 0 tests from"
    TIMEOUT 300)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Scene.SchemaValidates
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_scenes.py ${PROJECT_SOURCE_DIR})

set(run_demo ${CMAKE_CURRENT_SOURCE_DIR}/../Game/RunDemoExpecting.cmake)
set(scene_out ${CMAKE_CURRENT_BINARY_DIR}/scene-out)
set(scripts ${PROJECT_SOURCE_DIR}/tests/Scripts)
set(scenes ${PROJECT_SOURCE_DIR}/Assets/Scenes)
# ncl_scene_demo_test(<name> CODE <n> [STDERR <regex>] [NO_DIR <dir>] [FILES <f>...] [ENVIRONMENT <e>] ARGS <arg>...)
function(ncl_scene_demo_test name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "CODE;STDERR;NO_DIR" "ARGS;FILES;ENVIRONMENT")
    list(JOIN arg_ARGS "|" joined)
    list(JOIN arg_FILES "|" files)
    set(defs -DDEMO=$<TARGET_FILE:csc8503-demo> "-DARGS=${joined}" -DEXPECT_CODE=${arg_CODE} -DSKIP_CODE=3)
    if(DEFINED arg_STDERR)
        list(APPEND defs "-DEXPECT_STDERR=${arg_STDERR}")
    endif()
    if(DEFINED arg_NO_DIR)
        list(APPEND defs -DEXPECT_NO_DIR=${arg_NO_DIR})
    endif()
    if(files)
        list(APPEND defs "-DEXPECT_FILES=${files}")
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${run_demo})
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "NCL_TEST_SKIPPED" TIMEOUT 120)
    if(DEFINED arg_ENVIRONMENT)
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
    endif()
endfunction()

# One script per shipped scene (the derivations are in the scripts).
foreach(scene default capsule-forest mesh-maze)
    ncl_scene_demo_test(DemoScript.scene-${scene} CODE 0
        ARGS ${scripts}/scene-${scene}.txt --scene ${scenes}/${scene}.json --out ${scene_out}/${scene} --size 640x360)
endforeach()

# Each error row of docs/scene-files.md's table: exit 2 before the first frame, nothing written.
set(errors ${CMAKE_CURRENT_SOURCE_DIR}/errors)
function(ncl_scene_error name file regex)
    ncl_scene_demo_test(SceneError.${name} CODE 2 NO_DIR ${scene_out}/error-${name} STDERR "${regex}"
        ARGS ${scripts}/layers.txt --scene ${errors}/${file} --out ${scene_out}/error-${name} --size 640x360)
endfunction()
# syntax.json line 3 is `    {"name": "a" "layer": 1}`: the unexpected string "layer" ends at column 24.
ncl_scene_error(SyntaxError syntax.json "syntax\\.json:3:24: syntax error while parsing object")
ncl_scene_error(SchemaRule negative-radius.json "negative-radius\\.json: /objects/0/volume/radius: must be > 0, got -1")
ncl_scene_error(UnknownField unknown-field.json "/objects/0/colur: unknown field 'colur' \\(did you mean 'colour'\\?\\)")
ncl_scene_error(DuplicateName duplicate-name.json "/objects/1/name: duplicate name 'twin' \\(first at /objects/0\\)")
ncl_scene_error(ZeroQuaternion zero-quaternion.json "/objects/0/orientation: the quaternion \\[x, y, z, w\\] is zero")
ncl_scene_error(NonUnitQuaternion non-unit-quaternion.json "/objects/0/orientation: must be a unit quaternion .*got \\|q\\| = 2")
# infinity.json is `{"objects": [{"name": "far", "position": [0, 1e999, 0]}]}`: 1e999 starts at column 46.
ncl_scene_error(Infinity infinity.json "infinity\\.json:1:46: number '1e999' is not a finite number")
ncl_scene_error(NaN nan.json "nan\\.json:1:46: syntax error")
ncl_scene_error(SizeOutOfRange size-out-of-range.json "/objects/0/volume/halfDimensions/1: must be <= 1e\\+06, got 1")
ncl_scene_error(CapsuleTooShort capsule-too-short.json "/objects/0/volume/halfHeight: must be >= radius")
ncl_scene_error(WrongType wrong-type.json "/objects/0/layer: must be an integer from 0 to 31, got \"top\"")
ncl_scene_error(MissingObj missing-obj.json "/objects/0/volume/obj: .*no-such\\.obj: cannot read mesh: No such file or directory")
ncl_scene_error(BrokenObj broken-obj.json "/objects/0/volume/obj: .*broken\\.obj: ")
ncl_scene_error(MissingFile no-such-scene.json "no-such-scene\\.json: cannot read scene: No such file or directory")
ncl_scene_error(SceneIsFolder . "errors/\\.: cannot read scene: Is a directory")

# --update-goldens is refused under CI=true, before anything is run or written.
ncl_scene_demo_test(SceneDemo.UpdateGoldensRefusedUnderCI CODE 2 NO_DIR ${scene_out}/update-under-ci
    STDERR "--update-goldens is refused under CI=true" ENVIRONMENT CI=true
    ARGS ${scripts}/scene-expect-image.txt --update-goldens --out ${scene_out}/update-under-ci --size 640x360)
# expect image against the wrong golden: exit 1, the three pictures in --out and named on stderr.
ncl_scene_demo_test(SceneDemo.ExpectImageFails_WritesThreePictures CODE 1
    STDERR "scene-expect-image-fails\\.txt:8:1: expectation failed: .*pixels differ.*wrote .*default-scene\\.actual\\.png.*wrote .*default-scene\\.expected\\.png.*wrote .*default-scene\\.diff\\.png"
    FILES ${scene_out}/image-fails/default-scene.actual.png ${scene_out}/image-fails/default-scene.expected.png
          ${scene_out}/image-fails/default-scene.diff.png
    ARGS ${scripts}/scene-expect-image-fails.txt --scene ${scenes}/capsule-forest.json --out ${scene_out}/image-fails --size 640x360)
ncl_scene_demo_test(SceneDemo.ExpectImagePasses CODE 0
    ARGS ${scripts}/scene-expect-image.txt --out ${scene_out}/image-passes --size 640x360)
