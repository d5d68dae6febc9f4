/* STM32F103C8T6 (Blue Pill): 64 KB flash, 20 KB SRAM (DS5319 Table 2).
 *
 * The last page (page 63: 1 KB at 0x0800FC00, RM0008 §3.3.3) holds the calibration record,
 * erased and programmed by hal/stm32f1/flash.hpp. FLASH ends where it begins, so the link fails
 * ("region `FLASH' overflowed") before the image could grow into it, and a programmer that
 * erases only what an image covers leaves the record alone. */
MEMORY
{
    FLASH       (rx)  : ORIGIN = 0x08000000, LENGTH = 63K
    CALIBRATION (r)   : ORIGIN = 0x0800FC00, LENGTH = 1K
    RAM         (rwx) : ORIGIN = 0x20000000, LENGTH = 20K
}
__stack_size = 4K;
__calibration_start = ORIGIN(CALIBRATION);
__calibration_size = LENGTH(CALIBRATION);
/* The driver writes the page address to FLASH_AR as a constant (FlashPage63Policy::kAddress):
 * this region must stay that page. */
ASSERT(__calibration_start == 0x0800FC00 && __calibration_size == 1K,
       "CALIBRATION must be page 63 (hal/stm32f1/flash.hpp)")
ASSERT(ORIGIN(FLASH) + LENGTH(FLASH) <= __calibration_start,
       "FLASH overlaps the CALIBRATION page")
INCLUDE sections.ld
