/* SPDX-License-Identifier: MIT */
/* Memory map of qemu's -M mps2-an385 (Cortex-M3): 4 MiB of code RAM at 0
 * used as flash (the vector table must sit at 0), 4 MiB of RAM at
 * 0x20000000. The stack grows down from the top of RAM; newlib's heap
 * (for stdio buffers) grows up from `end`. */
MEMORY
{
	FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
	RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(qrtfw_reset)

SECTIONS
{
	.text : {
		KEEP(*(.vectors))
		*(.text .text.*)
		*(.rodata .rodata.*)
		KEEP(*(.init)) KEEP(*(.fini))
		. = ALIGN(4);
	} > FLASH

	.ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
	.ARM.exidx : {
		__exidx_start = .;
		*(.ARM.exidx* .gnu.linkonce.armexidx.*)
		__exidx_end = .;
	} > FLASH

	.preinit_array : { __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .; } > FLASH
	.init_array : { __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .; } > FLASH
	.fini_array : { __fini_array_start = .; KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) __fini_array_end = .; } > FLASH

	.data : {
		. = ALIGN(4);
		__data_start = .;
		*(.data .data.*)
		. = ALIGN(4);
		__data_end = .;
	} > RAM AT > FLASH
	__data_load = LOADADDR(.data);

	.bss (NOLOAD) : {
		. = ALIGN(4);
		__bss_start__ = .;
		*(.bss .bss.*)
		*(COMMON)
		. = ALIGN(4);
		__bss_end__ = .;
	} > RAM

	. = ALIGN(8);
	end = .;
	_end = .;
	__end__ = .;
	__stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
