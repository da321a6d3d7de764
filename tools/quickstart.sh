#!/usr/bin/env bash
# Set up, build and run, from a fresh Debian 12 machine.
#   tools/quickstart.sh demo   installs what is missing, builds the demo and its libraries only
#                              (not the tests), runs it on its default script
#                              (Assets/Scripts/demo.txt), writing PNGs and events.jsonl to out/
#   tools/quickstart.sh test   installs what is missing, builds, runs the whole test suite; a test
#                              that skips fails the run unless tests/skip-allowlist.txt says why
#   tools/quickstart.sh exercise DIR
#                              installs what is missing, builds the demo on the student's folder
#                              DIR (tools/exercise.sh init DIR makes one; preset "exercise",
#                              build/exercise) and runs the default script on it, writing PNGs,
#                              events.jsonl and report.html to DIR/out/; exits with the demo's code
#                              (1: an expect line of the script did not hold on DIR's code)
# Installs with apt when run as root; otherwise prints the exact apt line and exits 3.
# With CI=true it builds the "ci" preset (warnings are errors), else "default".
# Exit codes: 0 success; 2 bad usage; 3 packages missing and not root; else the failing step's code.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
case "$mode" in
    demo | test) ;;
    exercise)
        student=${2:-}
        if [ -z "$student" ] || [ ! -f "$student/CollisionDetection.cpp" ]; then
            echo "usage: $0 exercise DIR   (DIR: a student folder made by tools/exercise.sh init DIR)" >&2
            exit 2
        fi
        student=$(cd "$student" && pwd -P) ;;
    *) echo "usage: $0 demo|test|exercise DIR" >&2; exit 2 ;;
esac

packages=(
    build-essential cmake ninja-build pkg-config
    python3   # tools/check_layers.py (CTest: Layering.*), tools/check_skips.py (after each ctest)
    python3-jsonschema   # tests/Scenes/validate_scenes.py (CTest: Scene.SchemaValidates)
    libgtest-dev libglm-dev
    libstb-dev zlib1g-dev libegl-dev libgl-dev libosmesa6-dev libegl-mesa0 libgl1-mesa-dri
    libcli11-dev nlohmann-json3-dev libtinyobjloader-dev
    clang libclang-rt-14-dev   # .ci/run: the libFuzzer targets (preset "fuzz")
    libbullet-dev libembree-dev   # tests/bench: raycast-bench compares with Bullet 3 and Embree 3
    libavformat-dev libavcodec-dev libswscale-dev libavutil-dev   # --video (Plugins/Video), FFmpeg
    libpugixml-dev   # --junit (CSC8503/Demo/JUnitReport.cpp)
    libxml2-utils    # xmllint: tests/junit/check_junit.py validates JUnit XML against junit.xsd
    chromium         # tests/report/check_report.py opens --report's page headless (CTest: Report.*)
)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" -ne 0 ]; then
        echo "Missing packages. Install them with:" >&2
        echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
        exit 3
    fi
    echo "Installing: ${missing[*]}"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

preset=default
[ "${CI:-}" = "true" ] && preset=ci

if [ "$mode" = exercise ]; then
    # The exercise tree is its own (build/exercise); in CI its framework code keeps -Werror.
    cmake --preset exercise -DNCL_EXERCISE_DIR="$student" -DNCL_WARNINGS_AS_ERRORS="$([ "$preset" = ci ] && echo ON || echo OFF)"
    cmake --build --preset exercise   # the demo on the student's code
    exec build/exercise/CSC8503/csc8503-demo Assets/Scripts/demo.txt --out "$student/out" --report
fi

cmake --preset "$preset"

if [ "$mode" = demo ]; then
    cmake --build --preset "$preset" --target csc8503-demo   # the demo and its libraries only
    "build/$preset/CSC8503/csc8503-demo" Assets/Scripts/demo.txt --out out
else
    cmake --build --preset "$preset"
    # The packages above include Mesa, so GL tests must run: the test presets set
    # NCL_TEST_REQUIRE_GL=egl-surfaceless,osmesa (a missing backend fails, not skips), and any
    # test that still skips or does not run fails the step unless tests/skip-allowlist.txt says why.
    junit="$PWD/build/$preset/ctest-junit.xml"
    rm -f "$junit"
    status=0
    ctest --preset "$preset" --parallel "$(nproc)" --output-junit "$junit" || status=$?
    python3 tools/check_skips.py "$junit" || { skips=$?; [ "$status" -ne 0 ] || status=$skips; }
    exit "$status"
fi
