#!/usr/bin/env bash
# Doing the tutorial yourself.
#   tools/exercise.sh init DIR   makes DIR, a student's working folder outside this repository:
#                                the tutorial's functions as the tutorial starts them
#                                (CSC8503/Exercise/Template), a README.txt with the steps and a
#                                .gitignore. DIR must not exist or be an empty folder.
# Exit codes: 0 made; 2 bad usage; 3 DIR exists and is not an empty folder; 4 DIR is inside the
# repository; 5 DIR could not be written (nothing is left behind).
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd -P)
template="$repo/CSC8503/Exercise/Template"
files=(CollisionDetection.cpp GameWorld.cpp CameraRays.cpp FurtherWork.cpp)

usage() {
    echo "usage: $0 init DIR" >&2
    exit 2
}

[ $# -eq 2 ] && [ "$1" = init ] && [ -n "$2" ] || usage
dir=$2

if [ -e "$dir" ] || [ -L "$dir" ]; then
    if [ ! -d "$dir" ] || [ -L "$dir" ] || [ -n "$(ls -A -- "$dir" 2>/dev/null)" ]; then
        echo "$0: $dir exists and is not an empty folder; choose a new folder (nothing was written)" >&2
        exit 3
    fi
fi
abs=$(realpath -m -- "$dir")
case "$abs/" in
    "$repo"/*)
        echo "$0: $dir is inside the repository ($repo); make your folder outside it, e.g. ~/raycasting" >&2
        exit 4 ;;
esac

# Staged beside DIR and renamed into place, so a failure leaves nothing half-made.
parent=$(dirname -- "$abs")
if ! mkdir -p -- "$parent" 2>/dev/null || ! stage=$(mktemp -d "$parent/.exercise-init.XXXXXX" 2>/dev/null); then
    echo "$0: cannot write in $parent" >&2
    exit 5
fi
trap 'rm -rf -- "$stage"' EXIT
for f in "${files[@]}"; do
    cp -- "$template/$f" "$stage/$f"
done
esc() { printf '%s' "$1" | sed 's/[\\&|]/\\&/g'; }
sed -e "s|@REPO@|$(esc "$repo")|g" -e "s|@DIR@|$(esc "$abs")|g" "$repo/CSC8503/Exercise/StudentREADME.txt" > "$stage/README.txt"
printf '%s\n' "# What the build, the demo and the grader write" "out/" "grade/" "build/" > "$stage/.gitignore"
chmod 755 "$stage"
if [ -d "$abs" ]; then
    rmdir -- "$abs" 2>/dev/null || { echo "$0: $dir is not an empty folder any more" >&2; exit 3; }
fi
if ! mv -T -- "$stage" "$abs" 2>/dev/null; then
    echo "$0: cannot create $dir" >&2
    exit 5
fi
trap - EXIT
echo "Made $abs: ${files[*]}, README.txt, .gitignore."
echo "Next: tools/quickstart.sh exercise $abs   (README.txt has the steps)"
