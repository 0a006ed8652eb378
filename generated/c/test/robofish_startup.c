/* COPIED by `make generate` from csrc/robofish_startup.c (hand-written; edit that file, not this copy). */
/* robofish_startup.c: hand-written (no generated content); `make generate` copies it into generated/c/test.
 *
 * Minimal Cortex-M startup for the test firmware (mps2-an386 Cortex-M4F and mps2-an385 Cortex-M3 under QEMU;
 * any Cortex-M with the matching linker script): vector table, FPU enable (CPACR, only when compiled for an
 * FPU: __ARM_FP) before any float instruction, .data copy, .bss clear, then main. Faults and the exit code are reported through Arm semihosting (bkpt 0xAB).
 *   -DROBOFISH_FW_NEWLIB_CRT0: hand over to newlib's _start (rdimon.specs: printf over semihosting).
 *   otherwise: call main() directly and exit through semihosting with its return value.
 */
#include <stdint.h>

extern uint32_t _estack, _sidata, _sdata, _edata, _sbss, _ebss;
extern int main(void);
#ifdef ROBOFISH_FW_NEWLIB_CRT0
extern void _start(void);
#endif

void Reset_Handler(void);
void robofish_fault_handler(void);
void robofish_semihost_write0(const char *s);
void robofish_semihost_exit(int code);

/* SYS_WRITE0 (0x04): print a NUL-terminated string on the host. */
void robofish_semihost_write0(const char *s)
{
    register uint32_t r0 __asm__("r0") = 0x04u;
    register const char *r1 __asm__("r1") = s;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
}

/* SYS_EXIT (0x18): ADP_Stopped_ApplicationExit -> QEMU exit status 0, RunTimeErrorUnknown -> 1. */
void robofish_semihost_exit(int code)
{
    register uint32_t r0 __asm__("r0") = 0x18u;
    register uint32_t r1 __asm__("r1") = code == 0 ? 0x20026u : 0x20023u;
    __asm__ volatile("bkpt 0xAB" : : "r"(r0), "r"(r1) : "memory");
    for (;;) {
    }
}

void robofish_fault_handler(void)
{
    robofish_semihost_write0("FW_RESULT FAIL (fault/exception)\n");
    robofish_semihost_exit(1);
}

void Reset_Handler(void)
{
    uint32_t *src, *dst;
#if defined(__ARM_FP)
    /* CP10/CP11 full access: enable the single-precision FPU. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" : : : "memory");
#endif
    for (src = &_sidata, dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
#ifdef ROBOFISH_FW_NEWLIB_CRT0
    _start();
#else
    robofish_semihost_exit(main());
#endif
    for (;;) {
    }
}

/* Cortex-M vector table: initial SP, reset, 14 system exceptions; external IRQs are not used. */
__attribute__((section(".isr_vector"), used)) const uintptr_t robofish_vectors[16] = {
    (uintptr_t)&_estack,
    (uintptr_t)Reset_Handler,
    (uintptr_t)robofish_fault_handler, /* NMI */
    (uintptr_t)robofish_fault_handler, /* HardFault */
    (uintptr_t)robofish_fault_handler, /* MemManage */
    (uintptr_t)robofish_fault_handler, /* BusFault */
    (uintptr_t)robofish_fault_handler, /* UsageFault */
    0, 0, 0, 0,
    (uintptr_t)robofish_fault_handler, /* SVCall */
    (uintptr_t)robofish_fault_handler, /* DebugMonitor */
    0,
    (uintptr_t)robofish_fault_handler, /* PendSV */
    (uintptr_t)robofish_fault_handler, /* SysTick (polled, interrupt never enabled) */
};
