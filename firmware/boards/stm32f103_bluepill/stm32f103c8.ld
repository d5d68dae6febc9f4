/* STM32F103C8T6 (Blue Pill): 64 KB flash, 20 KB SRAM (DS5319 Table 2) */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 64K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 20K
}
__stack_size = 4K;
INCLUDE sections.ld
