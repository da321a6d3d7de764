#!/usr/bin/env bash
# One robustness case of csc8503-demo, run as CTest test Robustness.<CASE> (CMakeLists.txt):
# the real executable on a hostile input, checking the exact exit code, a key phrase of the
# message, and that a failure leaves no partial output behind.
#   demo_cases.sh CASE      with DEMO (csc8503-demo), TOOL (robustness-tool), SRC (the source
#                           tree) and WORK (a scratch folder, emptied first) in the environment.
# Exit 0 pass, 1 fail, 77 skipped (CTest SKIP_RETURN_CODE) where the machine cannot stage the case.
set -uo pipefail
case_name=${1:?usage: demo_cases.sh CASE}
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
        printf 'wait 1\n' >script.txt && chmod 000 script.txt
        if [ "$(id -u)" -eq 0 ]; then
            command -v setpriv >/dev/null || skip "root reads any file and setpriv is missing"
            chmod 755 "$WORK"
            setpriv --reuid=65534 --regid=65534 --clear-groups "$DEMO" script.txt --out out >log 2>&1
            got=$?; cat log
            [ "$got" -eq 2 ] || fail "exit code $got, expected 2"
            grep -qF "script.txt: cannot read script: Permission denied" log || fail "no reason"
        else
            run 2 "script.txt: cannot read script: Permission denied" script.txt --out out
        fi
        no_output ;;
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
        run 3 "assets/Textures/checkerboard.png: No such file or directory" script.txt --out out --assets assets ;;
    TextureCorrupt)
        copy_assets && head -c 40 "$SRC/Assets/Textures/checkerboard.png" >assets/Textures/checkerboard.png
        run 3 "assets/Textures/checkerboard.png: image decode:" script.txt --out out --assets assets
        [ ! -e out/a.png ] || fail "a picture was written" ;;
    TextureNotPNG)
        copy_assets && printf 'BM this is no png' >assets/Textures/checkerboard.png
        run 3 "assets/Textures/checkerboard.png: image decode:" script.txt --out out --assets assets ;;
    MeshMissing)
        copy_assets && rm assets/Meshes/torus.obj
        run 3 "assets/Meshes/torus.obj: cannot read: No such file or directory" script.txt --out out --assets assets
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
        grep -qE "a.png: write failed: (No space left on device|File too large)" log || fail "no reason given"
        [ ! -e small/out/a.png ] || fail "a partial a.png is left"
        complete_outputs small/out ;;
    OutputUnwritable)
        if mount_tmpfs ro ro,size=64k; then
            OUT=ro/out run_script 4 "ro/out: cannot create output folder: Read-only file system" "$shot"
        elif [ "$(id -u)" -ne 0 ]; then
            mkdir ro && chmod 555 ro
            OUT=ro/out run_script 4 "ro/out: cannot create output folder: Permission denied" "$shot"
        else
            skip "root without mount: cannot make a folder unwritable"
        fi ;;
    DumpSceneDevFull)
        run_script 4 "/dev/full: exists and is not a regular file" "$shot" --dump-scene /dev/full ;;
    DumpSceneNoFolder)
        run_script 4 "missing/scene.json: cannot create temporary file: No such file or directory" "$shot" --dump-scene missing/scene.json ;;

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
    *) fail "unknown case $case_name" ;;
esac
exit 0
