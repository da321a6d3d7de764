# The robustness cases of what the demo reads (scene, mesh, golden, script) and of the names it
# passes on: sourced by run_output_cases.sh for a case neither file holds, with demo_cases.sh's
# helpers (run, run_script, no_output, only_outputs, fail) and $shot, in $WORK.
# scene_with FILE NAME-JSON [VOLUME-JSON]: a one-object scene file.
scene_with() {
    printf '{"objects": [{"name": %s, "volume": %s}]}\n' "$2" "${3:-null}" >"$1"
}
# deep N OPEN CLOSE: N OPENs then N CLOSEs (a value N arrays deep).
deep() { [ -z "$2" ] || yes "$2" | head -n "$1" | tr -d '\n'; [ -z "$3" ] || yes "$3" | head -n "$1" | tr -d '\n'; }
# run_timed CODE PHRASE ARGS...: run with a 30 s limit, so a hang shows as 124.
run_timed() {
    local want=$1 phrase=$2; shift 2
    timeout -s KILL 30 "$DEMO" "$@" >log 2>&1 </dev/null
    local got=$?; cat log
    [ "$got" -eq "$want" ] || fail "exit code $got, expected $want (137: it hung)"
    grep -qF -- "$phrase" log || fail "output lacks '$phrase'"
    echo "ok: exit $got, '$phrase'"
}
# valid_xml FILE: well-formed XML 1.0 in the encoding it declares.
valid_xml() { xmllint --noout "$1" || fail "$1 is not XML"; echo "ok: $1 is well-formed XML"; }

case "$case_name" in
    InputSpecialFiles)
        # Devices, FIFOs, folders and files past the cap as scene, mesh, golden and script: refused
        # at once with the path and what it is; never a hang, an abort or a lock file left.
        printf '%s' "$shot" >script.txt
        run_timed 2 "/proc/self/mem: cannot read scene: Input/output error" script.txt --out out --scene /proc/self/mem; no_output
        run_timed 2 "/dev/zero: cannot read scene: it is a character device, not a regular file" script.txt --out out --scene /dev/zero; no_output
        mkfifo s.json
        run_timed 2 "s.json: cannot read scene: it is a FIFO (named pipe), not a regular file" script.txt --out out --scene s.json; no_output
        truncate -s 2G big.json
        run_timed 2 "big.json: the file is 2147483648 bytes; a scene may be at most 1073741824 bytes" script.txt --out out --scene big.json; no_output
        mkdir d.obj && scene_with m.json '"m"' '{"type": "Mesh", "obj": "d.obj"}'
        run_timed 2 "m.json: /objects/0/volume/obj: $WORK/d.obj: cannot read mesh: Is a directory" script.txt --out out --scene m.json; no_output
        mkfifo f.obj && scene_with m.json '"m"' '{"type": "Mesh", "obj": "f.obj"}'
        run_timed 2 "$WORK/f.obj: cannot read mesh: it is a FIFO (named pipe), not a regular file" script.txt --out out --scene m.json; no_output
        truncate -s 3G sparse.obj && scene_with m.json '"m"' '{"type": "Mesh", "obj": "sparse.obj"}'
        run_timed 2 "m.json: /objects/0/volume/obj: $WORK/sparse.obj: the file is 3221225472 bytes; a mesh may be at most 268435456 bytes" \
            script.txt --out out --scene m.json; no_output
        scene_with m.json '"m"' '{"type": "Mesh", "obj": "/dev/zero"}'
        run_timed 2 "/dev/zero: cannot read mesh: it is a character device" script.txt --out out --scene m.json; no_output
        mkfifo fifo.txt
        run_timed 2 "fifo.txt: cannot read script: it is a FIFO (named pipe), not a regular file" fifo.txt --out out; no_output
        # Goldens are read during the run: the expectation fails (exit 1), every output is whole.
        mkdir g.png && printf 'wait 1\nexpect image g.png\n' >script.txt
        run_timed 1 "g.png: cannot read image: Is a directory" script.txt --out out --size 64x64
        only_outputs out; rm -rf out
        mkfifo h.png && printf 'wait 1\nexpect image h.png\n' >script.txt
        run_timed 1 "h.png: cannot read image: it is a FIFO (named pipe), not a regular file" script.txt --out out --size 64x64
        only_outputs out ;;
    StopWhileLoading)
        # SIGTERM while a large scene loads stops the run there: 143, nothing written, within a
        # second (the loader asks every 1024 objects; a stop between setup steps only came 1.4 s late).
        python3 -c "
import json
print(json.dumps({'objects': [{'name': 'o%d' % i, 'volume': {'type': 'Sphere', 'radius': 1}, 'position': [i, 0, 0]}
                              for i in range(400000)]}))" >big.json
        printf '%s' "$shot" >script.txt
        "$DEMO" script.txt --out out --scene big.json >log 2>&1 & pid=$!
        sleep 0.3; kill -TERM $pid; start=$(date +%s%N)
        wait $pid; got=$?; cat log
        ms=$(( ($(date +%s%N) - start) / 1000000 )); echo "stopped $ms ms after SIGTERM"
        [ "$got" -eq 143 ] || fail "exit code $got, expected 143"
        [ "$ms" -le 1000 ] || fail "stopped $ms ms after SIGTERM, expected at most 1000 ms"
        grep -qF "stopped by SIGTERM before the first frame; nothing was written" log || fail "no account"
        no_output ;;
    InputDeepNesting)
        # A value 100,000 arrays deep where a name, a position or the camera goes: refused with a
        # short excerpt, never a stack overflow.
        printf '%s' "$shot" >script.txt
        { printf '{"objects": [{"name": '; deep 100000 '[' ']'; printf '}]}\n'; } >s.json
        run 2 "s.json: /objects/0/name: must be a string of 1 to 255 bytes, got [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[..." \
            script.txt --out out --scene s.json; no_output
        { printf '{"objects": [{"name": "a", "position": '; deep 100000 '[' ']'; printf '}]}\n'; } >s.json
        run 2 "s.json: /objects/0/position: must be an array of 3 numbers, got [[[[[[[[[[" script.txt --out out --scene s.json; no_output
        { printf '{"camera": '; deep 100000 '[' ']'; printf ', "objects": []}\n'; } >s.json
        run 2 "s.json: /camera: must be an object, got [[[[[[[[[[" script.txt --out out --scene s.json; no_output
        { printf '{"objects": [{"name": "a", "volume": {"type": "Sphere", "radius": '; deep 50000 '{"a":' ''; printf 'null'; deep 50000 '' '}'; printf '}}]}\n'; } >s.json
        run 2 's.json: /objects/0/volume/radius: must be a number, got {"a":{"a":{"a":' script.txt --out out --scene s.json; no_output ;;
    InputNamesNotText)
        # Control characters and malformed UTF-8 in names: escaped on the terminal, and the JUnit
        # file stays XML 1.0 in valid UTF-8.
        # The click selects "x<U+0001>y"; the expect line names "caf<0xE9>" (not UTF-8).
        printf '{"camera": {"position": [0, 0, 10], "pitch": 0, "yaw": 0},
                 "objects": [{"name": "x\\u0001y", "volume": {"type": "Sphere", "radius": 1}}]}\n' >s.json
        printf 'tap Q\nclick LEFT 32 32\nexpect selected caf\351\n' >script.txt
        run 1 "selected 'x\\x01y', expected 'caf\\xe9'" script.txt --out out --size 64x64 --scene s.json --junit j.xml
        valid_xml out/j.xml
        grep -qF 'x\x01y' out/j.xml && grep -qF 'caf\xe9' out/j.xml || fail "the name and the byte are not shown as escapes in the JUnit file"
        rm -rf out; cp script.txt "$(printf 'bad\377.txt')"
        run 1 "expectation failed" "$(printf 'bad\377.txt')" --out out --size 64x64 --scene s.json --junit j.xml
        valid_xml out/j.xml
        rm -rf out
        # An object named with an escape sequence (title, clear screen) in an error message.
        printf '{"objects": [{"name": "\\u001b]0;pwned\\u0007\\u001b[2J", "volume": null}, {"name": "\\u001b]0;pwned\\u0007\\u001b[2J", "volume": null}]}\n' >e.json
        printf '%s' "$shot" >script.txt
        run 2 "duplicate name '\\x1b]0;pwned\\x07\\x1b[2J'" script.txt --out out --scene e.json
        ! grep -q $'\033' log || fail "an escape byte reached the terminal"
        no_output ;;
    FailurePicturesPlanned)
        # expect image's failure pictures are planned with every other output: a screenshot of the
        # same name is refused before the first frame; two goldens named alike get distinct names.
        run_script 2 "script.txt:3:1: expect image's failure picture 'g.actual.png' is also written by line 2" \
            $'wait 1\nscreenshot g.actual.png\nexpect image sub/g.png\n'; no_output
        # Two 32x32 goldens against a 64x64 frame: each fails with an actual and an expected picture.
        # The goldens are made here (CI=true refuses --update-goldens, which protects shipped goldens).
        mkdir a b && (unset CI; OUT=goldens run_script 0 "updated golden" $'window 32 32\nwait 1\nexpect image a/g.png\nexpect image b/g.png\n' --update-goldens) || exit 1
        run_script 1 "wrote out/g-2.actual.png" $'wait 1\nexpect image a/g.png\nexpect image b/g.png\n' --report
        [ -f out/g.actual.png ] && [ -f out/g-2.actual.png ] || fail "the two failures do not have a picture each"
        grep -qF 'g.actual.png' out/report.html && grep -qF 'g-2.actual.png' out/report.html || fail "the report does not show both"
        only_outputs out ;;
    InputSmallOnes)
        printf '%s' "$shot" >script.txt
        # The place of a number beyond float range is the parser's, not the first same text.
        printf '{"objects": [\n{"name": "1e999", "volume": null,\n "position": [1e999, 0, 0]}]}\n' >s.json
        run 2 "s.json:3:15: number '1e999' is not a finite number (beyond float range)" script.txt --out out --scene s.json; no_output
        run 2 "--scene: the scene file name is empty" script.txt --out out --scene ""; no_output
        for v in 'nan nan nan' 'abc def ghi'; do
            printf 'v 0 0 0\nv %s\nv 0 1 0\nf 1 2 3\n' "$v" >m.obj
            printf '{"objects": [{"name": "m", "volume": {"type": "Mesh", "obj": "m.obj"}}]}\n' >m.json
            run 2 "m.json: /objects/0/volume/obj: $WORK/m.obj:2: vertex x '${v%% *}' is not a finite number" script.txt --out out --scene m.json
            no_output
        done
        # A 255-byte golden name is written by --update-goldens (its temporary name is short).
        name=$(printf 'g%.0s' $(seq 1 251)).png
        # Made here, so CI=true (which refuses --update-goldens for shipped goldens) is unset.
        (unset CI; run_script 0 "updated golden $name" "wait 1
expect image $name
" --update-goldens) || exit 1
        [ -f "$name" ] || fail "the golden was not written" ;;
    DumpScenePathNotText)
        # A mesh in a folder whose name is not UTF-8 (caf<0xE9>/): a dump that would have to name
        # that folder is refused before the first frame (JSON text is UTF-8); a dump beside the mesh
        # names it "m.obj" and reloads into the same world, byte for byte the same dump.
        dir=$(printf 'caf\351')
        mkdir "$dir" && printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$dir/m.obj"
        printf '{"objects": [{"name": "m", "volume": {"type": "Mesh", "obj": "m.obj"}}]}\n' >"$dir/s.json"
        printf '%s' "$shot" >script.txt
        run 2 "--dump-scene: 'd.json' cannot name the mesh of /objects/0 ('m'): its path from the dump's folder, 'caf\\xe9/m.obj', is not UTF-8" \
            script.txt --out out --scene "$dir/s.json" --dump-scene d.json
        no_output; [ ! -e d.json ] || fail "d.json was written"
        run 0 "wrote caf\\xe9/d.json" script.txt --out out --scene "$dir/s.json" --dump-scene "$dir/d.json"
        grep -qF '"obj": "m.obj"' "$dir/d.json" || fail "the dump does not name the mesh beside it: $(grep obj "$dir/d.json")"
        rm -rf out
        run 0 "wrote caf\\xe9/e.json" script.txt --out out --scene "$dir/d.json" --dump-scene "$dir/e.json"
        unchanged "$dir/e.json" "$dir/d.json" ;;
    ArgumentsNotText)
        # Command-line arguments holding an escape sequence and a byte that is not UTF-8 reach the
        # terminal as escapes, in the demo's own messages and in the option parser's.
        printf '%s' "$shot" >script.txt
        bad=$(printf '\033[2J\377')
        for a in "--size=$bad" "--junit=a$bad.xml" "--video=v$bad.mp4" "--msaa=$bad" "--gl=$bad" "--video-fps=$bad" "--x$bad"; do
            run 2 '\x1b[2J\xff' script.txt --out out "$a"
            ! LC_ALL=C grep -q $'[\033\377]' log || fail "a raw escape or 0xFF byte reached the terminal ($a)"
            no_output
        done
        run 3 "FFmpeg has no video encoder 'x\x1b[2J\xff'" script.txt --out out --video v.mp4 "--video-encoder=x$bad"
        ! LC_ALL=C grep -q $'[\033\377]' log || fail "a raw escape or 0xFF byte reached the terminal"
        no_output ;;
    *) fail "unknown case $case_name" ;;
esac
exit 0
