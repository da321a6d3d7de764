#!/usr/bin/env bash
# Grades a student folder (tools/exercise.sh init makes one) section by section.
#   tools/grade.sh DIR [--out OUT] [--sanitize] [--no-pictures] [--build BUILD]
#                      [--reference-demo EXE] [-- GRADER_OPTIONS...]
# Builds the exercise build on DIR (cmake preset "exercise", in BUILD, by default
# build/grade/<folder>-<hash>; later runs rebuild only what changed), then runs csc8503-grade:
# every section in its own process with limits, the grade printed, and OUT (default DIR/grade)
# holding grade.html (with the student's demo beside the reference demo on the same clicks),
# grade.json, grade.xml (JUnit) and grade.txt.
#   --sanitize      the student's code built with AddressSanitizer and UBSan; findings are reported
#                   with the student's file and line
#   --no-pictures   skip the demos (no GL needed; the page has no pictures)
#   GRADER_OPTIONS  passed to csc8503-grade: --section ID, --verbose, --cpu S, --wall S, --memory MIB
# Exit codes: 0 every required section passes; 1 some required check fails; 2 bad usage;
# 3 not a student folder; 4 the student's code does not compile (the first error printed with
# its file and line); 5 an output could not be written.
set -u
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

dir="" out="" build="" sanitize=OFF pictures=1 refdemo="" extra=()
while [ $# -gt 0 ]; do
    case "$1" in
        --out) [ $# -ge 2 ] || usage; out="$2"; shift 2 ;;
        --build) [ $# -ge 2 ] || usage; build="$2"; shift 2 ;;
        --reference-demo) [ $# -ge 2 ] || usage; refdemo="$2"; shift 2 ;;
        --sanitize) sanitize=ON; shift ;;
        --no-pictures) pictures=0; shift ;;
        -h|--help) usage ;;
        --) shift; extra=("$@"); break ;;
        -*) echo "grade.sh: unknown option $1" >&2; usage ;;
        *) [ -z "$dir" ] || usage; dir="$1"; shift ;;
    esac
done
[ -n "$dir" ] || usage

# The folder: a directory holding the four files, each a regular file under 1 MiB.
if [ ! -d "$dir" ]; then
    echo "grade.sh: $dir is not a folder (tools/exercise.sh init DIR makes a student folder)" >&2
    exit 3
fi
dir="$(cd "$dir" && pwd)"
for f in CollisionDetection.cpp GameWorld.cpp CameraRays.cpp FurtherWork.cpp; do
    if [ ! -f "$dir/$f" ]; then
        echo "grade.sh: $dir is not a student folder: $f is missing or not a regular file" \
             "(a student folder holds CollisionDetection.cpp, GameWorld.cpp, CameraRays.cpp, FurtherWork.cpp)" >&2
        exit 3
    fi
    if [ "$(stat -c %s "$dir/$f")" -gt 1048576 ]; then
        echo "grade.sh: $dir/$f is over 1 MiB: not a student's source file" >&2
        exit 3
    fi
done
[ -n "$out" ] || out="$dir/grade"
if [ -z "$build" ]; then
    hash="$(printf '%s' "$dir" | sha1sum | cut -c1-8)"
    build="$root/build/grade/$(basename "$dir" | tr -c 'A-Za-z0-9_.\n-' '_')-$hash"
fi
mkdir -p "$build" "$out" || exit 5
log="$build/grade-build.log"

# Configure once (or when --sanitize changes), then build only what changed.
cached_sanitize="$(sed -n 's/^NCL_GRADE_SANITIZE:BOOL=//p' "$build/CMakeCache.txt" 2>/dev/null)"
if [ ! -f "$build/build.ninja" ] || [ "$cached_sanitize" != "$sanitize" ]; then
    (cd "$root" && cmake --preset exercise -B "$build" -DNCL_EXERCISE_DIR="$dir" -DNCL_GRADE_SANITIZE="$sanitize") \
        > "$build/grade-configure.log" 2>&1 || { echo "grade.sh: configuring the exercise build failed" \
        "(see $build/grade-configure.log):" >&2; tail -20 "$build/grade-configure.log" >&2; exit 4; }
fi
targets=(csc8503-grade)
[ "$pictures" = 1 ] && targets+=(csc8503-demo)
started=$(date +%s.%N)
if ! cmake --build "$build" --target "${targets[@]}" > "$log" 2>&1; then
    # The compiler's first error, preferring one in the student's files.
    first="$(grep -m1 -E "^$dir/[^:]+:[0-9]+(:[0-9]+)?: (fatal )?error:" "$log")"
    if [ -n "$first" ]; then
        echo "grade.sh: the code in $dir does not compile:" >&2
        echo "  ${first#"$dir/"}" >&2
        if [[ "$first" =~ ^$dir/([^:]+):([0-9]+) ]]; then
            echo "  in ${BASH_REMATCH[1]}, line ${BASH_REMATCH[2]}: $(sed -n "${BASH_REMATCH[2]}p" "$dir/${BASH_REMATCH[1]}")" >&2
        fi
    else
        first="$(grep -m1 -E "(fatal )?error:|undefined reference" "$log")"
        echo "grade.sh: the build failed outside your files (the framework, or a link error):" >&2
        echo "  $first" >&2
    fi
    echo "  (the whole build log: $log)" >&2
    exit 4
fi
built=$(date +%s.%N)

args=(--out "$out")
if [ "$pictures" = 1 ]; then
    [ -n "$refdemo" ] || refdemo="$root/build/default/CSC8503/csc8503-demo"
    if [ -x "$refdemo" ]; then
        args+=(--student-demo "$build/CSC8503/csc8503-demo" --reference-demo "$refdemo"
               --script "$root/CSC8503/Grader/grade-clicks.txt" --scene "$root/Assets/Scenes/default.json")
    else
        echo "grade.sh: no reference demo at $refdemo (build it: cmake --preset default && cmake --build" \
             "build/default --target csc8503-demo, or pass --reference-demo): grading without pictures" >&2
    fi
fi
if [ "$sanitize" = ON ]; then
    export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1:abort_on_error=0:hard_rss_limit_mb=1024:allocator_may_return_null=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi
"$build/CSC8503/Grader/csc8503-grade" "${args[@]}" "${extra[@]}"
rc=$?
done_at=$(date +%s.%N)
awk -v a="$started" -v b="$built" -v c="$done_at" 'BEGIN { printf "build %.1f s, grade %.1f s\n", b - a, c - b }'
exit $rc
