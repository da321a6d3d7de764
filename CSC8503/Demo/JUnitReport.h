#pragma once
// --junit NAME: the run as JUnit XML, written with pugixml, in the form the common JUnit schema
// (tests/junit/junit.xsd, Jenkins' and GitLab's readers) accepts:
//   <testsuites tests failures errors time>
//     <testsuite name="demo.txt" tests failures errors="0" skipped="0" time timestamp hostname>
//       <properties> backend, window, frames, rays </properties>
//       <testcase name="demo.txt:17: expect selected cube-0-4" classname="demo" time="0.000012">
//         <failure message="selected 'floor', expected 'cube-0-4'" type="expect">...</failure>
//         <system-out>[[ATTACHMENT|out/ball.actual.png]] ...</system-out>   (failed image checks)
//       </testcase>
// One test case per `expect` line, in script order. Attachment paths are as the demo prints them
// (--out joined with the picture's name), so a CI job run from the same folder finds them.
#include "RunRecord.h"

#include <string>

namespace NCL::CSC8503 {
    // The XML text; `outDir` is --out as given (for attachment paths), `hostname` may be "".
    std::string JUnitXml(const RunRecord& run, const std::string& outDir, const std::string& hostname);
}
