// Float arithmetic on a core without an FPU compiles to soft-float calls (__aeabi_fmul...): the
// NO_SOFT_FLOAT symbol check must reject this object (a firmware build test, see
// firmware/boards/CMakeLists.txt).
float probe_uses_soft_float(float a, float b) {
    return a * b + a / b;
}
