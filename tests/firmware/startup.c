/* SPDX-License-Identifier: MIT */
/*
 * Bare-metal start-up for the portable runner on a Cortex-M3 (qemu
 * -M mps2-an385): the vector table, a reset handler that sets up C
 * (copies .data from flash, zeroes .bss), opens the semihosting console and
 * calls main(), and a fault handler that ends the run with a failure
 * instead of hanging until the timeout. Symbols come from mps2-an385.ld.
 */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start__[], __bss_end__[];
extern uint32_t __stack_top[];

int main(void);
void initialise_monitor_handles(void);
void qrtfw_reset(void);
void qrtfw_fault(void);

/* Semihosting call (ARM DUI 0471, "BKPT 0xAB" on M-profile). */
static uint32_t semihost(uint32_t op, const void *arg)
{
	register uint32_t r0 __asm__("r0") = op;
	register const void *r1 __asm__("r1") = arg;
	__asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
	return r0;
}

#define SYS_WRITE0 0x04u
#define SYS_EXIT 0x18u
#define ADP_STOPPED_RUNTIME_ERROR 0x20023u

void qrtfw_fault(void)
{
	/* Any exception here is a bug (there are no interrupts): say so and
	 * make qemu exit non-zero. */
	semihost(SYS_WRITE0, "qrt firmware: unexpected exception (fault)\n");
	for (;;)
		semihost(SYS_EXIT, (const void *)(uintptr_t)ADP_STOPPED_RUNTIME_ERROR);
}

/* newlib's exit() runs __libc_fini_array(), which ends in _fini(); crti.o
 * would supply it, but -nostartfiles leaves the start files out (this file
 * replaces them). Nothing needs finalising here. */
void _fini(void);
void _fini(void)
{
}

void qrtfw_reset(void)
{
	uint32_t *s = __data_load, *d = __data_start;
	while (d < __data_end)
		*d++ = *s++;
	for (d = __bss_start__; d < __bss_end__; d++)
		*d = 0;
#ifdef __ARM_FP
	/* A hard-float build (FW_FLOAT) needs the FPU switched on before the
	 * first floating-point instruction, or that instruction takes a
	 * UsageFault (NOCP): full access to CP10 and CP11 in CPACR. */
	*(volatile uint32_t *)0xE000ED88u |= UINT32_C(0xF) << 20;
	__asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
	initialise_monitor_handles();
	exit(main());
}

/* ARMv7-M vector table: initial SP, then the 15 system exceptions. */
struct vector_table {
	uint32_t *sp;
	void (*handler[15])(void);
};

__attribute__((section(".vectors"), used))
static const struct vector_table vectors = {
	__stack_top,
	{ qrtfw_reset, /* reset */
	  qrtfw_fault, /* NMI */
	  qrtfw_fault, /* HardFault */
	  qrtfw_fault, /* MemManage */
	  qrtfw_fault, /* BusFault */
	  qrtfw_fault, /* UsageFault */
	  0, 0, 0, 0, /* reserved */
	  qrtfw_fault, /* SVCall */
	  qrtfw_fault, /* DebugMonitor */
	  0, /* reserved */
	  qrtfw_fault, /* PendSV */
	  qrtfw_fault /* SysTick */ }
};
