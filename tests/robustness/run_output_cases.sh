# The robustness cases of the run's own outputs (--video, --junit, --report): sourced by
# demo_cases.sh for a case it does not hold, with its helpers (run, run_script, no_output,
# only_outputs, long_script, wait_pngs, fail) and $shot, in $WORK. Each exits as demo_cases.sh's do.
case "$case_name" in
    # Each refused before the first frame, unless it says otherwise.
    VideoUnknownExtension)
        run_script 2 "--video: 'run.avi' has an unknown video extension; use .mp4 (H.264), .webm (VP9) or .gif" "$shot" --video run.avi
        no_output ;;
    VideoHugeWindow)
        run_script 2 "--video: 'run.mp4': a 16384x16384 window is too large for a video: at most 8192 pixels a side" \
            "window 16384 16384
$shot" --video run.mp4
        no_output ;;
    VideoOddSize)
        run_script 2 "--video: 'run.mp4': H.264 in yuv420p needs an even width and height; the window is 65x64" \
            "window 65 64
$shot" --video run.mp4
        no_output ;;
    VideoNoEncoder)
        # An FFmpeg built without the encoder, as an encoder name this FFmpeg lacks: exit 3.
        run_script 3 "--video: 'run.mp4': FFmpeg has no video encoder 'none-such' for H.264" "$shot" --video run.mp4 --video-encoder none-such
        no_output ;;
    VideoUnwritable)
        # Where the video goes is a file (exit 4), or a screenshot's folder (exit 2): before the first frame.
        mkdir out && : >out/sub
        run_script 4 "--video: name 'sub/run.mp4' " "$shot" --video sub/run.mp4
        [ ! -e out/a.png ] || fail "a screenshot was written before the refusal"
        rm -r out
        run_script 2 "uses 'run.mp4' as a folder, but --video writes the file 'run.mp4'" 'wait 1
screenshot run.mp4/a.png
' --video run.mp4
        no_output ;;
    VideoSizeLimit)
        # The video outgrows RLIMIT_FSIZE mid-run: exit 4 naming it; no video and no temporary left.
        printf 'window 640 360\ntap Q\nwait 120\n' >script.txt
        prlimit --fsize=20000 "$DEMO" script.txt --out out --video run.mp4 >log 2>&1; got=$?; cat log
        [ "$got" -eq 4 ] || fail "exit code $got, expected 4"
        grep -qF "out/run.mp4: file size limit exceeded (RLIMIT_FSIZE)" log || fail "limit not named"
        [ ! -e out/run.mp4 ] || fail "a partial run.mp4 is left"
        only_outputs out ;;
    JUnitBadName)
        run_script 2 "--junit: name '../results.xml' must not climb out of the output folder" "$shot" --junit ../results.xml
        run_script 2 "--junit: name 'results.txt' must end in .xml" "$shot" --junit results.txt
        no_output ;;
    ReportOwnOutput)
        run_script 2 "--dump-scene: 'out/report.html' is the run's own --report file 'report.html'" "$shot" --report --dump-scene out/report.html
        run_script 2 "--dump-scene: 'out/j.xml' is the run's own --junit file 'j.xml'" "$shot" --junit j.xml --dump-scene out/j.xml
        no_output ;;
    ReportAfterFailedExpect)
        # An expect that fails (exit 1) still gets its report and JUnit file, whole.
        run_script 1 "report: out/report.html" 'wait 1
expect selected cube-0-4
' --report --junit j.xml
        [ -s out/report.html ] && [ -s out/j.xml ] || fail "report or JUnit file missing"
        grep -q "<failure" out/j.xml || fail "the failed expect is not a JUnit failure"
        only_outputs out ;;
    VideoStoppedBySignal)
        # SIGTERM mid-run: exit 143, no video, no report, no temporary.
        long_script script.txt 400
        "$DEMO" script.txt --out out --video run.mp4 --report >log 2>&1 & pid=$!
        wait_pngs out 3 "$pid" || fail "the run ended before 3 screenshots"
        kill -TERM "$pid"; wait "$pid"; got=$?; cat log
        [ "$got" -eq 143 ] || fail "exit code $got, expected 143"
        grep -qF "no scene dump, report, JUnit file or video" log || fail "the stop message does not say what was not written"
        [ ! -e out/run.mp4 ] && [ ! -e out/report.html ] || fail "a video or report was left"
        only_outputs out ;;
    ProgressOnTerminal)
        # A progress line on stderr when it is a terminal (script(1) gives the run one), none otherwise.
        long_script script.txt 150
        script -qec "'$DEMO' script.txt --out out --video run.mp4" /dev/null >tty.log 2>&1 || true
        grep -qE "frame [0-9]+ of [0-9]+ \([0-9]+%\), [0-9.]+ frames/s, [0-9]+ s left" tty.log || fail "no progress line on a terminal: $(tail -c 300 tty.log)"
        rm -rf out
        "$DEMO" script.txt --out out --video run.mp4 >log 2>&1 || fail "the run failed: $(tail -5 log)"
        ! grep -q "frames/s" log || fail "a progress line went to a file"
        echo "ok: progress on a terminal, none in a file" ;;
    *) . "$here/input_cases.sh" || fail "cannot read $here/input_cases.sh" ;;   # what the demo reads
esac
exit 0
