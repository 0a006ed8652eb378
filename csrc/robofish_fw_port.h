/* robofish_fw_port.h: hand-written (no generated content); `make generate` copies it into generated/c/test.
 *
 * Target port of the test firmware (robofish_fw_main.c) and the processor-in-the-loop firmware
 * (robofish_pil_main.c): an instruction counter, a calibration loop of known length, the stack pointer and
 * one semihosting call. Test code only (the controller, robofish.c, needs none of it). Supported:
 *   Arm Cortex-M (__arm__): SysTick at the processor clock (0xE000E010..18, 24 bit, counts down); under QEMU
 *     with -icount shift=0 it advances a fixed number of instructions per tick (calibrated at run time).
 *     Semihosting: bkpt 0xAB (Thumb).
 *   RISC-V (__riscv, machine mode): the minstret CSR (retired instructions; under QEMU -icount shift=0 it
 *     reads the instruction count, calibrated the same way). Semihosting: the slli/ebreak/srai sequence.
 * Counters are read as 32-bit values; fw_elapsed() gives the ticks between two reads (wrap-safe).
 */
#ifndef ROBOFISH_FW_PORT_H
#define ROBOFISH_FW_PORT_H

#include <stdint.h>

#if defined(__arm__)
#define FW_ARCH "arm"
#define FW_SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define FW_SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define FW_SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define FW_COUNTER "SysTick"

static void fw_counter_start(void)
{
    FW_SYST_RVR = 0xFFFFFFu;
    FW_SYST_CVR = 0u;
    FW_SYST_CSR = 0x5u; /* enable, processor clock, no interrupt */
}
static inline uint32_t fw_ticks(void) { return FW_SYST_CVR; }
/* SysTick counts down through 24 bits. */
static inline uint32_t fw_elapsed(uint32_t t0, uint32_t t1) { return (t0 - t1) & 0xFFFFFFu; }

/* 2 instructions per iteration (subs, bne). */
static __attribute__((noinline)) void fw_spin(uint32_t n)
{
    __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

static inline uint32_t fw_sp(void)
{
    uint32_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

static inline int fw_semihost(int op, void *arg)
{
    register int r0 __asm__("r0") = op;
    register void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

#elif defined(__riscv)
#define FW_ARCH "riscv"
#define FW_COUNTER "minstret"

static void fw_counter_start(void) {}
static inline uint32_t fw_ticks(void)
{
    uint32_t v;
    __asm__ volatile("csrr %0, minstret" : "=r"(v));
    return v;
}
/* minstret counts up. */
static inline uint32_t fw_elapsed(uint32_t t0, uint32_t t1) { return t1 - t0; }

/* 2 instructions per iteration (addi, bnez). */
static __attribute__((noinline)) void fw_spin(uint32_t n)
{
    __asm__ volatile("1: addi %0, %0, -1\n\tbnez %0, 1b" : "+r"(n));
}

static inline uint32_t fw_sp(void)
{
    uint32_t sp;
    __asm__ volatile("mv %0, sp" : "=r"(sp));
    return sp;
}

/* The RISC-V semihosting trap: uncompressed, in one aligned 12-byte block (the debugger looks at the
 * neighbours of the ebreak). */
static __attribute__((noinline, unused)) int fw_semihost(int op, void *arg)
{
    register int a0 __asm__("a0") = op;
    register void *a1 __asm__("a1") = arg;
    __asm__ volatile(".option push\n\t.option norvc\n\t.balign 16\n\t"
                     "slli zero, zero, 0x1f\n\tebreak\n\tsrai zero, zero, 7\n\t.option pop"
                     : "+r"(a0) : "r"(a1) : "memory");
    return a0;
}

#else
#error "robofish_fw_port.h: unsupported architecture (Arm Cortex-M or RISC-V)"
#endif

/* Semihosting operations (Arm semihosting specification, also used by RISC-V). */
#define FW_SYS_OPEN 0x01
#define FW_SYS_WRITE 0x05
#define FW_SYS_READ 0x06

/* Instructions per counter tick from two spin lengths (the call overhead cancels): out = {ticks of 20000
 * and 120000 iterations}; returns 200000 instructions per (ticks2 - ticks1) as a ratio num / den. */
typedef struct fw_calibration {
    uint32_t ticks_short, ticks_long, num, den, read_overhead;
} fw_calibration;

static void fw_calibrate(fw_calibration *cal)
{
    uint32_t t0, t1, e;
    int r;
    fw_counter_start();
    t0 = fw_ticks(); fw_spin(20000u); t1 = fw_ticks(); cal->ticks_short = fw_elapsed(t0, t1);
    t0 = fw_ticks(); fw_spin(120000u); t1 = fw_ticks(); cal->ticks_long = fw_elapsed(t0, t1);
    cal->num = 200000u;
    cal->den = cal->ticks_long - cal->ticks_short;
    cal->read_overhead = 0xFFFFFFFFu;
    for (r = 0; r < 16; ++r) {
        t0 = fw_ticks(); t1 = fw_ticks(); e = fw_elapsed(t0, t1);
        if (e < cal->read_overhead) cal->read_overhead = e;
    }
}

/* Ticks of a measured region (read overhead subtracted), converted to instructions (rounded). */
static inline uint32_t fw_instructions(const fw_calibration *cal, uint32_t ticks)
{
    uint64_t t = ticks > cal->read_overhead ? ticks - cal->read_overhead : 0u;
    return (uint32_t)((t * cal->num + cal->den / 2u) / cal->den);
}

#endif /* ROBOFISH_FW_PORT_H */
