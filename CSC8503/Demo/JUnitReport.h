#pragma once
// --junit NAME: the run as JUnit XML (pugixml) in the form tests/junit/junit.xsd accepts: one test
// case per `expect` line, in script order; docs/run-outputs.md shows the shape.
#include "RunRecord.h"

#include <string>

namespace NCL::CSC8503 {
    // The XML text; `outDir` is --out as given (for attachment paths), `hostname` may be "".
    std::string JUnitXml(const RunRecord& run, const std::string& outDir, const std::string& hostname);
}
