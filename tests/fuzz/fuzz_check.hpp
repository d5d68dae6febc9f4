#pragma once
// Invariant checks for the libFuzzer harnesses: a violated invariant prints what and where, then
// aborts, which libFuzzer reports as a crash and saves the input (crash-<sha1>).
#include <cstdio>
#include <cstdlib>
#include <string>

#define FUZZ_CHECK(cond, what)                                                                     \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            std::fprintf(stderr, "%s:%d: invariant violated: %s (%s)\n", __FILE__, __LINE__,       \
                         #cond, std::string(what).c_str());                                        \
            std::abort();                                                                          \
        }                                                                                          \
    } while (false)

namespace fuzz {

/// True when `error` starts with `name:N: ` for a line number N >= 1 followed by a cause.
inline bool names_line_and_cause(const std::string& error, const std::string& name) {
    if (error.compare(0, name.size() + 1, name + ":") != 0) {
        return false;
    }
    std::size_t i = name.size() + 1;
    const std::size_t digits = i;
    while (i < error.size() && error[i] >= '0' && error[i] <= '9') {
        ++i;
    }
    return i > digits && error[digits] != '0' && error.compare(i, 2, ": ") == 0 &&
           error.size() > i + 2;
}

} // namespace fuzz
