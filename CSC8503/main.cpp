// The demo: runs TutorialGame on a script of input, headless, and writes what it sees.
//   csc8503-demo [SCRIPT] [--out DIR] [--gl auto|egl-device|egl-surfaceless|osmesa] [--size WxH]
//                [--dump-scene FILE] [--assets DIR] [--msaa 1|4]
// Per screenshot it prints the file written; at the end a summary line. Exit codes: DemoOptions.h.
#include "DemoOptions.h"
#include "DemoRun.h"

int main(int argc, char** argv) {
    NCL::CSC8503::DemoOptions options;
    if (const int code = NCL::CSC8503::ParseDemoOptions(argc, argv, options); code >= 0) {
        return code;
    }
    return NCL::CSC8503::RunDemo(options);
}
