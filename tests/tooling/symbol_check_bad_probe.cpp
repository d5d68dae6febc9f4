// Deliberately uses what firmware must not: the check_elf_symbols test must reject this object.
#include <cstdio>
#include <cstdlib>

int probe_uses_heap_and_printf(int n) {
    void* p = std::malloc(static_cast<std::size_t>(n));
    std::printf("%p\n", p);
    std::free(p);
    return n;
}
