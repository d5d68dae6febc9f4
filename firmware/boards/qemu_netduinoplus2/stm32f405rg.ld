/* STM32F405RG as QEMU's netduinoplus2 models it: 1 MB flash, 128 KB SRAM at 0x20000000 (CCM not used) */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
__stack_size = 8K;
INCLUDE sections.ld
