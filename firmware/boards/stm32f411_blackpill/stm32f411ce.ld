/* STM32F411CEU6 (WeAct Black Pill): 512 KB flash, 128 KB SRAM (DS10314 Table 2).
 *
 * The last sector (sector 7: 128 KB at 0x08060000, RM0383 §3.3) holds the calibration record,
 * erased and programmed by hal/stm32f4/flash.hpp. FLASH ends where it begins, so the link fails
 * ("region `FLASH' overflowed") before the image could grow into it, and a programmer that
 * erases only what an image covers leaves the record alone. */
MEMORY
{
    FLASH       (rx)  : ORIGIN = 0x08000000, LENGTH = 384K
    CALIBRATION (r)   : ORIGIN = 0x08060000, LENGTH = 128K
    RAM         (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
__stack_size = 8K;
__calibration_start = ORIGIN(CALIBRATION);
__calibration_size = LENGTH(CALIBRATION);
/* The driver names the sector by number (FLASH_CR SNB = 7) and its address as a constant
 * (FlashSector7Policy::kAddress): this region must stay that sector. */
ASSERT(__calibration_start == 0x08060000 && __calibration_size == 128K,
       "CALIBRATION must be sector 7 (hal/stm32f4/flash.hpp)")
ASSERT(ORIGIN(FLASH) + LENGTH(FLASH) <= __calibration_start,
       "FLASH overlaps the CALIBRATION sector")
INCLUDE sections.ld
