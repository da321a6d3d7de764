#!/usr/bin/env bash
# One robustness case of csc8503-demo, run as CTest test Robustness.<CASE> (CMakeLists.txt):
# the real executable on a hostile input, checking the exact exit code, a key phrase of the
# message, and that a failure leaves no partial output behind.
#   demo_cases.sh CASE      with DEMO (csc8503-demo), TOOL (robustness-tool), SRC (the source
#                           tree) and WORK (a scratch folder, emptied first) in the environment.
# Exit 0 pass, 1 fail, 77 skipped (CTest SKIP_RETURN_CODE) where the machine cannot stage the case.
set -uo pipefail
case_name=${1:?usage: demo_cases.sh CASE}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DEMO:?}" "${TOOL:?}" "${SRC:?}" "${WORK:?}"
for m in "$WORK"/small "$WORK"/ro; do mountpoint -q "$m" 2>/dev/null && umount "$m"; done
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
# Keep ASan's quarantine small where it is in use, so peak RSS measures the program, not ASan.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=16"

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }

# run CODE PHRASE ARGS...: runs the demo, output in $WORK/log; checks the code and the phrase.
run() {
    local want=$1 phrase=$2; shift 2
    "$DEMO" "$@" >log 2>&1
    local got=$?
    cat log
    [ "$got" -eq "$want" ] || fail "exit code $got, expected $want"
    grep -qF -- "$phrase" log || fail "output lacks '$phrase'"
    echo "ok: exit $got, '$phrase'"
}
# run_script CODE PHRASE TEXT [ARGS...]: the same on a script file holding TEXT.
run_script() {
    local want=$1 phrase=$2 text=$3; shift 3
    printf '%s' "$text" >script.txt
    run "$want" "$phrase" script.txt --out "${OUT:-out}" --size 64x64 "$@"
}
# no_output: a run refused before its first frame writes nothing at all.
no_output() { [ ! -e out ] || fail "output folder created: $(ls -A out)"; }
# complete_outputs DIR: every PNG decodes, every events.jsonl line parses, no temporaries left.
complete_outputs() {
    local summary
    summary=$("$TOOL" check-outputs "$1") || fail "incomplete output: $summary"
    echo "$summary"
    case "$summary" in *"temporaries 0"*) ;; *) fail "temporary files left: $summary" ;; esac
}
# unchanged FILE COPY: the file a link pointed at is byte-identical afterwards.
unchanged() { cmp -s "$1" "$2" || fail "$1 was changed: $(head -c 200 "$1")"; echo "ok: $1 byte-identical"; }
# only_outputs DIR: no temporary left, and the lock file is gone.
only_outputs() {
    complete_outputs "$1"
    [ ! -e "$1/.csc8503-demo.lock" ] || fail "the lock file is left in $1"
}
# long_script FILE N: N frames, a click and a screenshot on each, 96x54 pixels.
long_script() {
    { echo "window 96 54"; echo "tap Q"
      for i in $(seq 1 "$2"); do echo "click LEFT $((i % 90 + 2)) 27"; echo "screenshot s$i.png"; done; } >"$1"
}
# wait_pngs DIR N PID: until DIR holds N screenshots, or the process has ended.
wait_pngs() {
    for _ in $(seq 1 600); do
        [ "$(find "$1" -name 's*.png' 2>/dev/null | wc -l)" -ge "$2" ] && return 0
        kill -0 "$3" 2>/dev/null || return 1
        sleep 0.1
    done
    return 1
}
copy_assets() { cp -r "$SRC/Assets" assets && printf 'wait 1\nscreenshot a.png\n' >script.txt; }
# mount_tmpfs DIR OPTIONS: a private small file system, or skip when mounting is not allowed.
mount_tmpfs() {
    mkdir -p "$1"
    mount -t tmpfs -o "$2" tmpfs "$1" 2>/dev/null || return 1
    trap "umount '$WORK/$1' 2>/dev/null" EXIT
}

shot='wait 1
screenshot a.png
'
case "$case_name" in
    # --- 0 and 1 ---
    Success)
        run_script 0 "frames 1, rays 0, screenshots 1" "$shot"
        complete_outputs out ;;
    ExpectFailed)
        run_script 1 "script.txt:2:1: expectation failed" $'wait 1\nexpect selected no-such-object\n' ;;

    # --- 2: bad usage ---
    UnknownOption)   run 2 "--bogus" --bogus ;;
    BadSize)         run 2 "--size: 0x0 is outside 1x1..16384x16384" --size 0x0; no_output ;;
    HugeSize)        run 2 "--size: '100000x100000' is not WIDTHxHEIGHT" --size 100000x100000 ;;
    BadGLName)       run 2 "--gl" --gl vulkan ;;
    # --- 2: bad scripts (nothing run, nothing written) ---
    UnknownCommand)  run_script 2 "script.txt:2:1: unknown command 'clik' (did you mean 'click'?)" $'wait 1\nclik LEFT\n'; no_output ;;
    UnknownKey)      run_script 2 "script.txt:1:5: unknown key 'QQ' (did you mean 'Q'?)" $'tap QQ\n'; no_output ;;
    WrongArgCount)   run_script 2 "script.txt:1:1: 'mouse' takes 2 arguments" $'mouse 10\n'; no_output ;;
    NotANumber)      run_script 2 "script.txt:1:10: camera y 'ten' is not a number" $'camera 0 ten 0 0 0\n'; no_output ;;
    NaNAndInfinity)  run_script 2 "script.txt:1:8: camera x 'nan' is not a finite number" $'camera nan 0 0 0 0\ncamera 0 -inf 0 0 0\nmove Infinity 1\n'
                     grep -qF "script.txt:2:10: camera y '-inf' is not a finite number" log || fail "-inf not reported"
                     grep -qF "script.txt:3:6: move dx 'Infinity' is not a finite number" log || fail "Infinity not reported"; no_output ;;
    BeyondFloat)     run_script 2 "script.txt:1:8: camera x '1e39'" $'camera 1e39 0 0 0 0\n'; no_output ;;
    NegativeFrames)  run_script 2 "script.txt:1:6: frame count '-5' is out of range (1 to 10000000)" $'wait -5\n'; no_output ;;
    HugeFrames)      run_script 2 "script.txt:1:6: frame count '99999999999' is out of range (1 to 10000000)" $'wait 99999999999\n'; no_output ;;
    MouseOutside)    run_script 2 "mouse position (65, 10) is outside the 64x64 window" $'mouse 65 10\n'; no_output ;;
    WindowNotFirst)  run_script 2 "script.txt:2:1: 'window' must be the first command in the script" $'wait 1\nwindow 64 64\n'; no_output ;;
    Window0x0)       run_script 2 "script.txt:1:8: window width" $'window 0 0\nwait 1\n'; no_output ;;
    WindowHuge)      run_script 2 "script.txt:1:8: window width" $'window 100000 100000\nwait 1\n'; no_output ;;
    EmptyScript)     run_script 2 "script.txt: the script has no commands" ''; no_output ;;
    BinaryScript)    head -c 4096 "$DEMO" >script.txt
                     run 2 "NUL byte; this looks like a binary file" script.txt --out out; no_output ;;
    TenMegabyteLine) { echo "wait 1"; head -c $((10 << 20)) /dev/zero | tr '\0' a; echo; } >script.txt
                     run 2 "script.txt:2:1: line is 10485760 bytes long" script.txt --out out; no_output ;;
    MissingScript)   run 2 "missing.txt: cannot read script: No such file or directory" missing.txt --out out; no_output ;;
    ScriptIsFolder)  mkdir folder; run 2 "folder: cannot read script: Is a directory" folder --out out; no_output ;;
    UnreadableScript)
        if [ "$(id -u)" -eq 0 ]; then
            command -v setpriv >/dev/null || skip "root reads any file and setpriv is missing"
            # uid 65534 may not be able to enter the checkout (a mode-700 clone in root's home):
            # it runs a world-readable copy of the demo in a folder under /tmp that it can enter.
            scratch=$(mktemp -d /tmp/ncl-unreadable-XXXXXX) || fail "mktemp"
            trap 'rm -rf "$scratch"' EXIT
            chmod 755 "$scratch" && cp "$DEMO" "$scratch/csc8503-demo" && chmod 755 "$scratch/csc8503-demo"
            printf 'wait 1\n' >"$scratch/script.txt" && chmod 000 "$scratch/script.txt"
            # shellcheck disable=SC2086  # DEMO_ARGS: extra words, from UnreadableScriptPrivateCheckout
            (cd "$scratch" && setpriv --reuid=65534 --regid=65534 --clear-groups ./csc8503-demo script.txt --out out ${DEMO_ARGS:-}) >log 2>&1
            got=$?; cat log
            [ "$got" -eq 2 ] || fail "exit code $got, expected 2"
            grep -qF "script.txt: cannot read script: Permission denied" log || fail "no reason"
            [ ! -e "$scratch/out" ] || fail "output folder created"
        else
            printf 'wait 1\n' >script.txt && chmod 000 script.txt
            run 2 "script.txt: cannot read script: Permission denied" script.txt --out out
        fi
        no_output ;;
    UnreadableScriptPrivateCheckout)
        # Case 11 staged: the demo and its assets inside a mode-700 folder owned by root (a clone
        # in /root), and UnreadableScript run on them: uid 65534 can enter neither, and the case
        # still passes (the script is read and refused before the asset folder is looked at).
        # Not root: the unprivileged run is this user, who can enter its own checkout; nothing to stage.
        [ "$(id -u)" -eq 0 ] || { echo "not root: UnreadableScript runs as this user; nothing to stage"; exit 0; }
        mkdir -m 700 private && cp "$DEMO" private/csc8503-demo && cp -r "$SRC/Assets" private/Assets
        DEMO="$WORK/private/csc8503-demo" WORK="$WORK/private/work" DEMO_ARGS="--assets $WORK/private/Assets" \
            bash "$0" UnreadableScript >log 2>&1
        got=$?; cat log
        [ "$got" -eq 0 ] || fail "UnreadableScript with the demo in a mode-700 folder: exit $got"
        grep -qF "cannot read script: Permission denied" log || fail "no reason" ;;
    ScreenshotAbsolute) run_script 2 "screenshot name '/tmp/a.png'" $'wait 1\nscreenshot /tmp/a.png\n'; no_output ;;
    ScreenshotDotDot)   run_script 2 "screenshot name '../a.png'" $'wait 1\nscreenshot ../a.png\n'
                        run_script 2 "pickmap name 'x/../../b.png'" $'wait 1\npickmap x/../../b.png\n'; no_output ;;

    # --- 3: bad environment ---
    NoGLBackend)
        # Every backend's library is an empty file first on the search path: dlopen fails for each.
        mkdir stubs && : >stubs/libEGL.so.1 && : >stubs/libOSMesa.so.8
        printf '%s' "$shot" >script.txt
        LD_LIBRARY_PATH="$WORK/stubs" "$DEMO" script.txt --out out >log 2>&1; got=$?; cat log
        [ "$got" -eq 3 ] || fail "exit code $got, expected 3"
        for b in egl-device egl-surfaceless osmesa; do grep -qF "$b: $WORK/stubs/" log || fail "$b not named"; done
        [ ! -e out/a.png ] || fail "a picture was written" ;;
    BadGLEnvironment)
        printf '%s' "$shot" >script.txt
        NCL_GL=vulkan "$DEMO" script.txt --out out >log 2>&1; got=$?; cat log
        [ "$got" -eq 3 ] || fail "exit code $got, expected 3"
        grep -qF "NCL_GL='vulkan' is not a GL backend" log || fail "NCL_GL not named" ;;
    AssetsMissing)
        printf '%s' "$shot" >script.txt
        run 3 "/nonexistent: asset folder not found" script.txt --out out --assets /nonexistent
        [ ! -e out/a.png ] || fail "a picture was written" ;;
    ShaderMissing)
        copy_assets && rm assets/Shaders/pick.frag
        run 3 "assets/Shaders/pick.frag: No such file or directory" script.txt --out out --assets assets ;;
    ShaderBroken)
        copy_assets && printf '#version 330 core\nvoid main() { this is not glsl; }\n' >assets/Shaders/scene.frag
        run 3 "assets/Shaders/scene.frag:2:" script.txt --out out --assets assets
        [ ! -e out/a.png ] || fail "a picture was written" ;;
    ShaderBinary)
        copy_assets && head -c 2000 "$DEMO" >assets/Shaders/overlay.vert
        run 3 "assets/Shaders/overlay.vert" script.txt --out out --assets assets ;;
    TextureMissing)
        copy_assets && rm assets/Textures/checkerboard.png
        run 3 "assets/Textures/checkerboard.png: cannot read image: No such file or directory" script.txt --out out --assets assets ;;
    TextureCorrupt)
        copy_assets && head -c 40 "$SRC/Assets/Textures/checkerboard.png" >assets/Textures/checkerboard.png
        run 3 "assets/Textures/checkerboard.png: image decode:" script.txt --out out --assets assets
        [ ! -e out/a.png ] || fail "a picture was written" ;;
    TextureNotPNG)
        copy_assets && printf 'BM this is no png' >assets/Textures/checkerboard.png
        run 3 "assets/Textures/checkerboard.png: image decode:" script.txt --out out --assets assets ;;
    MeshMissing)
        copy_assets && rm assets/Meshes/torus.obj
        run 3 "assets/Meshes/torus.obj: cannot read mesh: No such file or directory" script.txt --out out --assets assets
        [ ! -e out/events.jsonl ] || fail "an event log was started" ;;
    MeshBroken)
        copy_assets && printf 'v 0 0 0\nf 1 2 9\n' >assets/Meshes/torus.obj
        run 3 "assets/Meshes/torus.obj: " script.txt --out out --assets assets ;;

    # --- 4: I/O failure ---
    OutUnderRegularFile)
        : >file; OUT=file/out run_script 4 "file/out: cannot create output folder" "$shot" ;;
    OutIsRegularFile)
        : >file; OUT=file run_script 4 "file: cannot create output folder" "$shot" ;;
    DiskFull)
        # A 64 KiB file system: the first 1280x720 screenshot does not fit.
        if mount_tmpfs small size=64k; then
            how="tmpfs of 64 KiB"
        else
            # No mount: a 64 KiB file size limit instead (SIGXFSZ ignored, so write fails EFBIG).
            mkdir -p small; how="RLIMIT_FSIZE 64 KiB"
        fi
        printf 'window 1280 720\nclick LEFT 640 360\nscreenshot a.png\n' >script.txt
        if [ "$how" = "tmpfs of 64 KiB" ]; then
            "$DEMO" script.txt --out small/out --msaa 1 >log 2>&1; got=$?
        else
            (trap '' XFSZ; ulimit -f 64; exec "$DEMO" script.txt --out small/out --msaa 1) >log 2>&1; got=$?
        fi
        cat log; echo "staged with: $how"
        [ "$got" -eq 4 ] || fail "exit code $got, expected 4"
        if [ "$how" = "tmpfs of 64 KiB" ]; then
            grep -q "a.png: write failed: No space left on device" log || fail "no reason given"
        else
            grep -q "a.png: file size limit exceeded" log || fail "no reason given"
        fi
        [ ! -e small/out/a.png ] || fail "a partial a.png is left"
        complete_outputs small/out ;;
    OutputUnwritable)
        if mount_tmpfs ro ro,size=64k; then
            OUT=ro/out run_script 4 "ro/out: cannot create output folder: Read-only file system" "$shot"
        elif [ "$(id -u)" -ne 0 ]; then
            mkdir -p ro && chmod 555 ro  # mount_tmpfs made the folder before its mount failed
            OUT=ro/out run_script 4 "ro/out: cannot create output folder: Permission denied" "$shot"
        else
            skip "root without mount: cannot make a folder unwritable"
        fi ;;
    DumpSceneDevFull)
        run_script 2 "--dump-scene: '/dev/full' exists and is not a regular file; not replaced" "$shot" --dump-scene /dev/full
        no_output ;;
    DumpSceneNoFolder)
        run_script 2 "--dump-scene: 'missing/scene.json' cannot be written: its folder 'missing' does not exist" "$shot" --dump-scene missing/scene.json
        no_output ;;
    DumpSceneIsFolder)
        # Case 5: '.', a trailing slash and an existing folder are refused before the first frame.
        run_script 2 "--dump-scene: '.' names a folder" "$shot" --dump-scene .; no_output
        run_script 2 "--dump-scene: 'dumps/' names a folder" "$shot" --dump-scene dumps/; no_output
        mkdir dumps; run_script 2 "--dump-scene: 'dumps' is a folder" "$shot" --dump-scene dumps; no_output ;;
    DumpSceneOwnOutput)
        # Case 5: the dump may not replace the run's own log, lock file or screenshot.
        run_script 2 "--dump-scene: 'out/events.jsonl' is the run's own event log" "$shot" --dump-scene out/events.jsonl; no_output
        run_script 2 "--dump-scene: 'out/a.png' is the run's own screenshot 'a.png' (script.txt:2:1)" "$shot" --dump-scene out/a.png; no_output
        run_script 2 "is the run's lock file" "$shot" --dump-scene out/.csc8503-demo.lock; no_output
        run_script 0 "wrote out/scene.json" "$shot" --dump-scene out/scene.json
        only_outputs out ;;

    # --- what --out already holds (cases 1 to 4): replaced, never written through ---
    EventLogSymlink)
        printf 'precious\n' >victim.txt && cp victim.txt victim.copy
        mkdir out && ln -s ../victim.txt out/events.jsonl
        run_script 0 "rays 1" $'tap Q\nclick LEFT 32 32\nscreenshot a.png\n'
        unchanged victim.txt victim.copy
        [ -f out/events.jsonl ] && [ ! -L out/events.jsonl ] || fail "events.jsonl is not a new plain file"
        [ "$(wc -l <out/events.jsonl)" -eq 1 ] || fail "events.jsonl does not hold exactly this run's one ray"
        only_outputs out ;;
    EventLogHardLink)
        printf 'precious\n' >victim.txt && cp victim.txt victim.copy
        mkdir out && ln victim.txt out/events.jsonl && ln victim.txt out/a.png
        run_script 0 "rays 1" $'tap Q\nclick LEFT 32 32\nscreenshot a.png\n'
        unchanged victim.txt victim.copy
        [ "$(stat -c %h victim.txt)" -eq 1 ] || fail "a hard link to victim.txt is left in out/"
        only_outputs out ;;
    EventLogFifo)
        # Case 3: a FIFO at the log's name is replaced, never opened (opening it would block).
        mkdir out && mkfifo out/events.jsonl
        printf 'tap Q\nclick LEFT 32 32\nscreenshot a.png\n' >script.txt
        timeout 60 "$DEMO" script.txt --out out --size 64x64 >log 2>&1 </dev/null; got=$?; cat log
        [ "$got" -eq 0 ] || fail "exit code $got, expected 0 (124: it hung)"
        [ -f out/events.jsonl ] && [ ! -p out/events.jsonl ] || fail "events.jsonl is not a plain file"
        only_outputs out ;;
    SymlinkedSubfolder)
        # Case 2: a link already inside --out is not followed; nothing appears outside --out.
        mkdir elsewhere out && ln -s ../elsewhere out/sub
        run_script 4 "script.txt:2:1: screenshot name 'sub/new/x.png' cannot be written: out/sub is a symbolic link" \
            $'wait 1\nscreenshot sub/new/x.png\n'
        [ -z "$(ls -A elsewhere)" ] || fail "written outside --out: $(ls -AR elsewhere)"
        [ ! -e out/events.jsonl ] || fail "a run refused before its first frame started a log" ;;
    LongName)
        # Case 4: a 255-byte name (the parser's limit) is written; the temporary name is short.
        name=$(printf 'a%.0s' $(seq 1 251)).png
        run_script 0 "wrote out/$name" "wait 1
screenshot $name
"
        [ -f "out/$name" ] || fail "the 255-byte name was not written"
        only_outputs out ;;
    FileAndFolder)
        run_script 2 "script.txt:3:1: screenshot name 'a.png/b.png' uses 'a.png' as a folder, but line 2 writes the file 'a.png'" \
            $'wait 1\nscreenshot a.png\nscreenshot a.png/b.png\n'; no_output
        run_script 2 "script.txt:3:1: screenshot name 'a.png' is a file, but line 2 writes 'a.png/b.png' inside it as a folder" \
            $'wait 1\nscreenshot a.png/b.png\nscreenshot a.png\n'; no_output ;;
    EventLogAsFolder)
        run_script 2 "script.txt:2:1: screenshot name 'events.jsonl/x.png' uses 'events.jsonl' as a folder, but that is the event log's name" \
            $'wait 1\nscreenshot events.jsonl/x.png\n'; no_output
        run_script 2 "uses '.csc8503-demo.lock' as a folder, but that is the lock file's name" \
            $'wait 1\nscreenshot .csc8503-demo.lock/x.png\n'; no_output ;;
    DuplicateName)
        run_script 2 "script.txt:3:12: screenshot name 'a.png' is already used on line 2" \
            $'wait 1\nscreenshot a.png\nscreenshot a.png\n'; no_output ;;
    FolderAtOutputName)
        mkdir -p out/a.png out/events.jsonl
        run_script 4 "script.txt:2:1: screenshot name 'a.png' cannot be written: out/a.png is a folder" "$shot"
        grep -qF "out/events.jsonl: the event log cannot be written: out/events.jsonl is a folder" log || fail "log clash not named"
        [ -z "$(find out -type f)" ] || fail "something was written: $(find out -type f)" ;;
    PathTooLong)
        # Case 4: the folder's path plus the name past PATH_MAX is refused before the first frame.
        deep=$(printf 'd%.0s' $(seq 1 200)); p=out
        while [ ${#p} -lt $((4096 - ${#WORK} - 300)) ]; do p=$p/$deep; done
        mkdir -p "$p"
        OUT=$p run_script 4 "makes a path of" "wait 1
screenshot $(printf 'b%.0s' $(seq 1 251)).png
"
        grep -qF "this system allows PATH_MAX (4096)" log || fail "PATH_MAX not named"
        [ -z "$(find out -type f)" ] || fail "something was written" ;;

    # --- signals, stdout, limits, other runs (cases 6 to 10) ---
    StdoutClosedReader)
        # Case 6: `| head -1` closes stdout after one line: every output is still written, exit 4.
        long_script script.txt 20
        "$DEMO" script.txt --out out 2>err | head -1 >first; got=${PIPESTATUS[0]}; cat first err
        [ "$got" -eq 4 ] || fail "exit code $got, expected 4"
        grep -qF "stdout: cannot write: Broken pipe; the run went on and every output was still written" err || fail "no stdout message"
        [ "$(find out -name 's*.png' | wc -l)" -eq 20 ] || fail "not every screenshot was written"
        only_outputs out ;;
    StdoutFull)
        printf '%s' "$shot" >script.txt
        "$DEMO" script.txt --out out --size 64x64 >/dev/full 2>err; got=$?; cat err
        [ "$got" -eq 4 ] || fail "exit code $got, expected 4"
        grep -qF "stdout: cannot write: No space left on device" err || fail "no stdout message"
        [ -f out/a.png ] || fail "a.png was not written"
        "$DEMO" script.txt --out out2 --size 64x64 >&- 2>err; got=$?; cat err
        [ "$got" -eq 4 ] || fail "closed stdout: exit code $got, expected 4"
        grep -qF "stdout was closed when the run started" err || fail "closed stdout not reported"
        "$TOOL" check-outputs out2 >/dev/null || fail "a closed stdout broke an output" ;;
    FileSizeLimit)
        # Case 7: RLIMIT_FSIZE is an error naming the file, not a SIGXFSZ death; no temporary left.
        printf 'window 1280 720\nclick LEFT 640 360\nscreenshot a.png\n' >script.txt
        prlimit --fsize=20000 "$DEMO" script.txt --out out >log 2>&1; got=$?; cat log
        [ "$got" -eq 4 ] || fail "exit code $got, expected 4"
        grep -qF "script.txt:3:1: out/a.png: file size limit exceeded" log || fail "limit not named"
        [ ! -e out/a.png ] || fail "a partial a.png is left"
        only_outputs out ;;
    EventLogSizeLimit)
        { echo "window 16 16"; echo "tap Q"; for i in $(seq 1 200); do echo "click LEFT 8 8"; done; } >script.txt
        prlimit --fsize=20000 "$DEMO" script.txt --out out >log 2>&1; got=$?; cat log
        [ "$got" -eq 4 ] || fail "exit code $got, expected 4"
        grep -qF "out/events.jsonl: cannot write: file size limit exceeded" log || fail "limit not named"
        ! grep -q "No space left" log || fail "reported as a full disk"
        only_outputs out ;;
    ConcurrentRuns)
        # Case 8: a second run into the same folder is refused at once; the first loses nothing.
        long_script script.txt 120
        "$DEMO" script.txt --out out >first.log 2>&1 & pid=$!
        wait_pngs out 3 $pid || fail "the first run ended early: $(tail -3 first.log)"
        "$DEMO" script.txt --out out >log 2>&1; got=$?; cat log
        [ "$got" -eq 4 ] || fail "second run: exit code $got, expected 4"
        grep -qF "out: another run (PID $pid) is writing into this folder" log || fail "no PID named"
        wait $pid; first=$?; tail -2 first.log
        [ "$first" -eq 0 ] || fail "first run: exit $first"
        [ "$(wc -l <out/events.jsonl)" -eq 120 ] || fail "the first run's log lost lines: $(wc -l <out/events.jsonl)"
        only_outputs out ;;
    OutRemovedMidRun)
        # Case 9: --out moved away (then removed) mid-run: exit 4, nothing re-created at the path.
        long_script script.txt 2000
        "$DEMO" script.txt --out out >log 2>&1 & pid=$!
        wait_pngs out 3 $pid || fail "the run ended early: $(tail -3 log)"
        mv out gone; wait $pid; got=$?; cat log | tail -3
        [ "$got" -eq 4 ] || fail "exit code $got, expected 4"
        grep -qF "out: the output folder was moved or replaced during the run; nothing more is written" log || fail "no message"
        [ ! -e out ] || fail "the output folder was re-created"
        "$DEMO" script.txt --out out2 >log 2>&1 & pid=$!
        wait_pngs out2 3 $pid || fail "the run ended early: $(tail -3 log)"
        # Stopped while the folder is removed: a run that writes faster than rm -rf deletes would
        # otherwise keep the folder non-empty and win the race (seen once the renderer got faster).
        kill -STOP $pid; rm -rf out2; kill -CONT $pid; wait $pid; got=$?; tail -3 log
        [ "$got" -eq 4 ] || fail "removed: exit code $got, expected 4"
        grep -qE "out2: the output folder was (removed|moved or replaced) during the run" log || fail "no message"
        [ ! -e out2 ] || fail "the removed folder was re-created" ;;
    StaleTemporaries)
        # Case 10: temporaries of dead processes are removed; a live process's and others stay.
        sleep 0 & dead=$!; wait $dead
        mkdir -p out/sub
        for f in out/$(printf '.ncl-%08x-00000001.tmp' "$dead") out/sub/$(printf '.ncl-%08x-00000002.tmp' "$dead") \
                 out/$(printf '.ncl-%08x-00000003.tmp' $$) out/.keep.tmp; do echo x >"$f"; done
        run_script 0 "screenshots 1" "$shot"
        [ -z "$(find out -name "$(printf '.ncl-%08x-*' "$dead")")" ] || fail "a dead run's temporaries are left"
        [ -e "out/$(printf '.ncl-%08x-00000003.tmp' $$)" ] || fail "a live process's temporary was removed"
        [ -e out/.keep.tmp ] || fail "a file not of the pattern was removed" ;;
    SigTerm|SigInt)
        # Case 10: the run stops after the current frame, whole lines, no temporaries, 143 / 130.
        sig=TERM; code=143; [ "$case_name" = SigInt ] && { sig=INT; code=130; }
        long_script script.txt 2000
        "$DEMO" script.txt --out out >log 2>&1 & pid=$!
        wait_pngs out 5 $pid || fail "the run ended early: $(tail -3 log)"
        kill -$sig $pid; wait $pid; got=$?; tail -3 log
        [ "$got" -eq $code ] || fail "exit code $got, expected $code"
        grep -qE "stopped by SIG$sig after frame [0-9]+: wrote out/events.jsonl \([0-9]+ whole lines\), [0-9]+ screenshots" log || fail "no account"
        n=$(sed -n 's/.*(\([0-9]*\) whole lines).*/\1/p' log)
        [ "$(wc -l <out/events.jsonl)" -eq "$n" ] || fail "events.jsonl holds $(wc -l <out/events.jsonl) lines, the account says $n"
        only_outputs out ;;

    # --- the smaller messages ---
    OutEmpty)        run 2 "--out: the output folder name is empty" --out ""; no_output ;;
    MsaaNotAllowed)  run 2 "--msaa: '4.0' is not allowed; use 1 (no multisampling) or 4" --msaa 4.0; no_output ;;
    EmptyScriptArgument) run 2 "script: the script argument is empty" "" --out out; no_output ;;
    OutDanglingSymlink)
        ln -s nowhere out
        run_script 4 "out: is a symbolic link to 'nowhere', which does not exist" "$shot"
        [ ! -e nowhere ] || fail "the link's target was created" ;;
    ClickAtWidth)
        run_script 2 "script.txt:1:1: click position (64, 10) is not a pixel of the 64x64 window (x 0 to 63, y 0 to 63)" $'click LEFT 64 10\n'; no_output
        run_script 2 "click position (0, 64) is not a pixel" $'click LEFT 0 64\n'; no_output
        run_script 0 "rays 1" $'tap Q\nclick LEFT 63 63\n' ;;
    FramebufferTooBig)
        # A 16384x16384 4-sample framebuffer under a 3 GB address-space limit: the driver cannot
        # allocate it; the message gives the size, the likely reasons and what to try. ASan needs
        # terabytes of address space for its shadow, so an ASan build cannot be limited this way:
        # there the case only says so (it is checked by every other build).
        if grep -q __asan_init "$DEMO"; then echo "ASan build: an address-space limit cannot be staged"; exit 0; fi
        printf 'wait 1\n' >script.txt
        prlimit --as=3000000000 "$DEMO" script.txt --out out --size 16384x16384 >log 2>&1; got=$?; cat log
        [ "$got" -eq 3 ] || fail "exit code $got, expected 3"
        grep -qF "16384x16384 with 4 samples could not be made: the GL driver may be out of memory, or the size may exceed its GL_MAX_RENDERBUFFER_SIZE; try a smaller --size (or window line) or --msaa 1" log || fail "no advice" ;;
    ExpectQuotesBoth)
        run_script 1 "script.txt:2:1: expectation failed: selected nothing, expected 'no-such-object'" $'wait 1\nexpect selected no-such-object\n'
        run_script 1 "expectation failed: the last ray missed, expected hit 'floor'" $'tap Q\nclick LEFT 1 1\nexpect hit floor\n' --dump-scene d.json ;;
    NoShaderCache)
        # Mesa writes its shader cache under $XDG_CACHE_HOME (else the user's ~/.cache, from the
        # password database, not $HOME) whatever --out says; --no-shader-cache stops it.
        unset MESA_SHADER_CACHE_DIR MESA_SHADER_CACHE_DISABLE MESA_GLSL_CACHE_DISABLE
        printf '%s' "$shot" >script.txt; mkdir c1 c2
        XDG_CACHE_HOME="$WORK/c1" "$DEMO" script.txt --out o1 --size 64x64 >log 2>&1 || { cat log; fail "run without the flag"; }
        [ -n "$(find c1 -type f)" ] || skip "this Mesa wrote no shader cache; nothing to switch off"
        echo "without the flag: $(find c1 -type f | wc -l) files in the shader cache"
        XDG_CACHE_HOME="$WORK/c2" run 0 "screenshots 1" script.txt --out o2 --size 64x64 --no-shader-cache
        [ -z "$(find c2 -mindepth 1)" ] || fail "--no-shader-cache: Mesa still wrote $(find c2 -type f | wc -l) files" ;;

    # --- interrupted and long runs ---
    KilledRunLeavesCompleteFiles)
        # A long run with a click and a screenshot every few frames, killed with SIGKILL once some
        # pictures exist: every PNG left decodes, every events.jsonl line parses.
        { echo "window 320 180"; echo "tap Q"
          for i in $(seq 1 2000); do echo "click LEFT $((i % 300 + 10)) 90"; echo "screenshot s$i.png"; done; } >script.txt
        "$DEMO" script.txt --out out >log 2>&1 &
        pid=$!
        for _ in $(seq 1 600); do
            n=$(find out -name 's*.png' 2>/dev/null | wc -l)
            [ "$n" -ge 8 ] && break
            kill -0 $pid 2>/dev/null || break
            sleep 0.1
        done
        kill -KILL $pid 2>/dev/null || fail "the run ended before it could be killed: $(tail -3 log)"
        wait $pid 2>/dev/null
        echo "killed after $(find out -name 's*.png' | wc -l) pictures"
        summary=$("$TOOL" check-outputs out) || fail "incomplete output after kill: $summary"
        echo "$summary"
        case "$summary" in *"events 0,"*) fail "no events logged before the kill" ;; esac
        # At most the one PNG being written can be left as a (hidden) temporary.
        temps=$(echo "$summary" | sed 's/.*temporaries //'); [ "$temps" -le 1 ] || fail "$temps temporaries" ;;
    LongRunFlatMemory)
        # 100 000 frames with a mouse ray cast on every other frame and one debug line per ray,
        # against 10 000: the peak RSS must not grow with the frame count.
        make_script() {   # FRAMES: alternate LEFT clicks (ray) and RIGHT clicks, one frame each
            { echo "window 64 64"; echo "tap Q"
              yes $'click LEFT 32 32\nclick RIGHT 20 20' | head -n $(($1 - 1)); echo "screenshot end.png"; } >"$2"
        }
        make_script 10000 short.txt; make_script 100000 long.txt
        start=$(date +%s)
        "$TOOL" maxrss "$DEMO" short.txt --out o-short --msaa 1 >short.log 2>&1 || { cat short.log; fail "short run failed"; }
        "$TOOL" maxrss "$DEMO" long.txt --out o-long --msaa 1 >long.log 2>&1 || { cat long.log; fail "long run failed"; }
        tail -2 short.log long.log
        short=$(sed -n 's/^maxrss //p' short.log); long=$(sed -n 's/^maxrss //p' long.log)
        lines=$(wc -l <o-long/events.jsonl)
        echo "peak RSS: 10k frames ${short} KiB, 100k frames ${long} KiB; events ${lines}; $(( $(date +%s) - start )) s"
        grep -qF "frames 100000," long.log || fail "the long run did not run 100000 frames"
        [ "$lines" -ge 49000 ] || fail "only $lines events logged"
        [ $((long - short)) -lt $((24 * 1024)) ] || fail "peak RSS grew by $((long - short)) KiB from 10k to 100k frames" ;;
    DefaultDemoRun)
        # The README's first command, by hand: under the asan preset this is the leak check.
        run 0 "expectations" --out out
        grep -qE "expectations [0-9]+ passed, 0 failed" log || fail "an expectation failed"
        complete_outputs out ;;
    *) . "$here/run_output_cases.sh" || fail "cannot read $here/run_output_cases.sh" ;;   # --video, --junit, --report
esac
exit 0
