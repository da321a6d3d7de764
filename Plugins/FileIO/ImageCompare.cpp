#include "ImageCompare.h"

NCL::Rendering::PNGOptions GoldenCompare::GoldenPNGOptions() {
    NCL::Rendering::PNGOptions small;
    small.filter = -1;
    small.zlibLevel = 9;
    small.zlibStrategy = 0;
    return small;
}
