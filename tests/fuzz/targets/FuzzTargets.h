#pragma once
// The fuzz targets, as plain functions so that one body serves two drivers:
//   - libFuzzer (FuzzerMain.cpp, built with NCL_BUILD_FUZZERS and clang's -fsanitize=fuzzer),
//   - FuzzReplayTests (a GoogleTest in every build), which feeds each file of the seed corpora
//     and of tests/fuzz/regressions/<target>/ through the same function.
// Each returns 0 on an input that keeps every invariant; a broken invariant goes through Fail()
// below, which aborts under libFuzzer (a crash, the input saved) and, in the replay test, returns
// non-zero so that one bad file fails its own check, named, and the other files still run.
#include <cstddef>
#include <cstdint>

namespace NCL::Fuzz {
    // Prints "fuzz invariant broken: <what>" to stderr, then aborts (the default, for libFuzzer)
    // or returns 1 (after SetAbortOnFailure(false)). Targets write `return Fail("...");`.
    int Fail(const char* what);
    void SetAbortOnFailure(bool abort);
    // The script language: ParseScript on the bytes as text; when it parses, every frame of the
    // ScriptRunner is run (bounded: scripts of more than MaxRunFrames frames run their first
    // MaxRunFrames) and the frame count is checked against TotalFrames().
    int ScriptTarget(const std::uint8_t* data, std::size_t size);
    // The texture/PNG loader: DecodeImage on the bytes; a success must give a non-empty image
    // with width * height * 4 bytes, within the decoder's dimension limit.
    int ImageTarget(const std::uint8_t* data, std::size_t size);
    // The JSON the demo writes (SceneToJson, RayEventToJson): a world and ray events built from
    // the bytes (names with any bytes, floats with any bit pattern, NaN and infinities included)
    // are written as the demo writes them and must re-parse with nlohmann::json.
    int JsonTarget(const std::uint8_t* data, std::size_t size);
    // The OBJ mesh loader: LoadOBJFromText on the bytes; a failure must name the file and leave
    // no mesh, a success must give a mesh whose indices are all in range and that a ray can test.
    int ObjTarget(const std::uint8_t* data, std::size_t size);
    // The scene file loader (--scene): ParseScene on the bytes; a failure must name the file and
    // return no objects, a success must hold every rule (unique names, layers, finite values, unit
    // orientations, sizes in range), build a world, and dump to JSON that loads back.
    int SceneTarget(const std::uint8_t* data, std::size_t size);

    constexpr long long MaxRunFrames = 200000;
}
