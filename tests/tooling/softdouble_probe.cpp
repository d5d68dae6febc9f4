// Double arithmetic on a single-precision FPU (Cortex-M4F) compiles to soft-float calls
// (__aeabi_dmul...): the NO_SOFT_DOUBLE symbol check must reject this object (a firmware build
// test, see firmware/boards/CMakeLists.txt).
double probe_uses_soft_double(double a, double b) {
    return a * b + a / b;
}
