/* Output sections shared by every MCU. The MCU's script defines MEMORY (FLASH, RAM) and
 * __stack_size, then INCLUDEs this file.
 *
 * The stack: the main stack pointer starts at the end of RAM and grows down towards .bss. The
 * .stack_reservation section claims __stack_size bytes after .bss, so the link fails with
 * "region `RAM' overflowed" when static data leaves less than that for the stack. */
ENTRY(Reset_Handler)

SECTIONS
{
    .isr_vector ORIGIN(FLASH) :
    {
        KEEP(*(.isr_vector))
    } > FLASH

    .text :
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .init_array :
    {
        . = ALIGN(4);
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
    } > FLASH

    .data :
    {
        . = ALIGN(4);
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH
    _sidata = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        _sbss = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM

    .stack_reservation (NOLOAD) :
    {
        . = ALIGN(8);
        __stack_limit = .;
        . = . + __stack_size;
        . = ALIGN(8);
    } > RAM

    _estack = ORIGIN(RAM) + LENGTH(RAM);
    ASSERT(__stack_limit + __stack_size <= _estack, "the stack reservation does not fit in RAM")

    /* No heap: the firmware never allocates (a ctest check inspects every image's symbols). */
    /DISCARD/ :
    {
        *(.note.GNU-stack)
    }
}
