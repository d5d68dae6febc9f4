/* STM32F100RB as QEMU's stm32vldiscovery models it: 128 KB flash, 8 KB SRAM */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 128K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 8K
}
/* 3K: replay-fw's worst case is 2420 B on ARMv6-M (main loop 1952 B + nested exception
   handlers; toolchain/check_stack.sh), beyond 2K. RAM use: ~2 KB .data/.bss + 3 KB stack. */
__stack_size = 3K;
INCLUDE sections.ld
