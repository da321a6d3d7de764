#pragma once
// Which names a script may give its screenshots and pickmaps. Outputs are written inside the
// output folder (--out) and nowhere else, so a name is a relative path that cannot climb out.
#include <string>
#include <string_view>

namespace NCL::CSC8503 {
    // "" when `name` is acceptable, else the reason, worded to follow "screenshot name 'X' ":
    //   "must be relative to the output folder"       - starts with '/'
    //   "must not contain a backslash"
    //   "must not climb out of the output folder with '..'"
    //   "must not contain empty or '.' path components" - "a//b.png", "./a.png", "a/"
    //   "must end in .png"                             - lower-case extension only
    //   "needs a name before .png"                     - ".png", "shots/.png"
    // (`extension` is ".png" for screenshots and pickmaps; the demo's --junit and --video names
    // are checked with theirs.)
    //   "is longer than 255 bytes"
    //   "must not contain control characters"
    // Sub-folders ("shots/a.png") are allowed; the writer creates them.
    std::string CheckOutputName(std::string_view name, std::string_view extension = ".png");
}
