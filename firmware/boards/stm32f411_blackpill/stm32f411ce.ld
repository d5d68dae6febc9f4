/* STM32F411CEU6 (WeAct Black Pill): 512 KB flash, 128 KB SRAM (DS10314 Table 2) */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 512K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
__stack_size = 8K;
INCLUDE sections.ld
