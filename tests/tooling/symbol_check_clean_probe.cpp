// Plain arithmetic: the check_elf_symbols test must accept this object.
int probe_is_clean(int n) {
    return n * 3 + 1;
}
