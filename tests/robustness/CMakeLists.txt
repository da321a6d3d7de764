# The demo under hostile inputs, through the real executable: each case of demo_cases.sh (and of
# run_output_cases.sh, which it sources for the --video, --junit and --report cases) is one
# CTest test, Robustness.<case>, checking the exit code, a key phrase and what is left on disk.
# ExtremeObjectsTests: objects at 1e7 and with zero or negative scale, hit and drawn.
if(NOT TARGET csc8503-demo)
    return()
endif()

add_executable(robustness-tool robustness_tool.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(robustness-tool PRIVATE OpenGLRendering nlohmann_json::nlohmann_json ncl_warnings)

set(NCL_ROBUSTNESS_CASES
    Success ExpectFailed
    UnknownOption BadSize HugeSize BadGLName
    UnknownCommand UnknownKey WrongArgCount NotANumber NaNAndInfinity BeyondFloat NegativeFrames
    HugeFrames MouseOutside WindowNotFirst Window0x0 WindowHuge EmptyScript BinaryScript
    TenMegabyteLine MissingScript ScriptIsFolder UnreadableScript ScreenshotAbsolute ScreenshotDotDot
    NoGLBackend BadGLEnvironment AssetsMissing ShaderMissing ShaderBroken ShaderBinary TextureMissing MeshMissing MeshBroken
    TextureCorrupt TextureNotPNG
    OutUnderRegularFile OutIsRegularFile DiskFull OutputUnwritable DumpSceneDevFull DumpSceneNoFolder
    KilledRunLeavesCompleteFiles LongRunFlatMemory DefaultDemoRun
    UnreadableScriptPrivateCheckout DumpSceneIsFolder DumpSceneOwnOutput
    EventLogSymlink EventLogHardLink EventLogFifo SymlinkedSubfolder LongName FileAndFolder EventLogAsFolder
    DuplicateName FolderAtOutputName PathTooLong
    StdoutClosedReader StdoutFull FileSizeLimit EventLogSizeLimit ConcurrentRuns OutRemovedMidRun
    StaleTemporaries SigTerm SigInt
    OutEmpty MsaaNotAllowed EmptyScriptArgument OutDanglingSymlink ClickAtWidth ExpectQuotesBoth NoShaderCache FramebufferTooBig
    VideoUnknownExtension VideoHugeWindow VideoOddSize VideoNoEncoder VideoUnwritable VideoSizeLimit JUnitBadName
    ReportOwnOutput ReportAfterFailedExpect VideoStoppedBySignal ProgressOnTerminal
    InputSpecialFiles StopWhileLoading InputDeepNesting InputNamesNotText FailurePicturesPlanned InputSmallOnes
    DumpScenePathNotText ArgumentsNotText)
foreach(case ${NCL_ROBUSTNESS_CASES})
    add_test(NAME Robustness.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_cases.sh ${case})
    set_tests_properties(Robustness.${case} PROPERTIES
        SKIP_RETURN_CODE 77
        TIMEOUT 300
        LABELS robustness
        ENVIRONMENT "DEMO=$<TARGET_FILE:csc8503-demo>;TOOL=$<TARGET_FILE:robustness-tool>;SRC=${PROJECT_SOURCE_DIR};WORK=${CMAKE_CURRENT_BINARY_DIR}/work/${case}")
endforeach()


ncl_add_test_area(RobustnessTests ExtremeObjectsTests.cpp)
target_link_libraries(RobustnessTests PRIVATE GameTechRenderer CSC8503Game)
