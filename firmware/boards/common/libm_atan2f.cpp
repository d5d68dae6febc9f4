// The images' atan2f (the Euler output's only libm function besides sqrtf): the compact one of
// compact_atan2f.hpp, which the linker takes in place of newlib's atan2f + atanf. Compiled
// without LTO (firmware/boards/CMakeLists.txt), like mem.cpp: the call to atan2f appears only in
// code generation.
#include "firmware/boards/common/compact_atan2f.hpp"

extern "C" float atan2f(float y, float x) {
    return firmware::compact_atan2f(y, x);
}
