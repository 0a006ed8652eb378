/* robofish_pil_main.c: hand-written (no generated content); `make generate` copies it into generated/c/test.
 *
 * Processor-in-the-loop (PIL) firmware: the controller runs on the (emulated) target, the plant on the host
 * (robofish.runtime.pil). Generic over the stable C API: per 'I' frame robofish_init (law 0, the paper's) or
 * robofish_init_integral (law 1), then robofish_set_governor (gov, or NULL when the frame's governor flag is 0),
 * with the p, k, ki, gov, cfg the host sends (ROBOFISH_NP, NK, NKI, NGOV, NCFG elements: whatever the API takes);
 * robofish_step_full once per 'S' frame (robofish_step plus u, v, lam_next, xi_next, eta, g, which the host
 * loop records). Build with -DROBOFISH_WITH_INTEGRAL for the integral law and the governor (without it their
 * init reports ERR_NOT_BUILT). Test code; the link is semihosting (SYS_READ / SYS_WRITE on ":tt", i.e. QEMU's
 * stdin/stdout: a binary pipe), the only target-specific part is robofish_fw_port.h.
 *
 * Frames (little-endian; real = robofish_real, 4 or 8 bytes):
 *   target -> host at start: hello = u32 magic 0x4C495046 ("FPIL"), u32 version 2, u32 sizeof(real),
 *       u32 NX, NLAM, NREF, NP, NK, NCFG, NTAIL, NU, NXI, NKI, NGOV, u32 calibration num, den, read overhead (ticks)
 *   host -> target 'I' + u32 law + u32 governor + p[NP] k[NK] ki[NKI] gov[NGOV] cfg[NCFG]
 *       reply: i32 status of the init (if not 0), else of set_governor
 *   host -> target 'S' + x[NX] ref[NREF] dt            reply: i32 status, u32 instructions of the step
 *       (counter around robofish_step_full, read overhead subtracted), u32 stack bytes of the step
 *       (painted high-water mark), tail[NTAIL] u[NU] v[NU] lam_next[NLAM] xi_next[NXI] eta g
 *   host -> target 'Q' (or end of input): exit (status 0 after 'Q', 3 at end of input, 4 on a bad frame).
 */
#include "robofish.h"
#include "robofish_fw_port.h"

#include <stdint.h>

#define PIL_MAGIC 0x4C495046u
#define PIL_VERSION 2u
#define PIL_N_INIT (ROBOFISH_NP + ROBOFISH_NK + ROBOFISH_NKI + ROBOFISH_NGOV + ROBOFISH_NCFG)
#define PIL_N_STEP (ROBOFISH_NX + ROBOFISH_NREF + 1)
#define PIL_N_REPLY (ROBOFISH_NTAIL + 2 * ROBOFISH_NU + ROBOFISH_NLAM + ROBOFISH_NXI + 2)
#define PIL_N_DIMS 11
#define PAINT_BYTES 4096u
#define PAINT_WORD 0xDEADBEEFu

typedef robofish_real real;

static int h_in = -1, h_out = -1;

static int sh_open(const char *name, uint32_t mode)
{
    uintptr_t a[3];
    a[0] = (uintptr_t)name;
    a[1] = mode;
    a[2] = 3u; /* strlen(":tt") */
    return fw_semihost(FW_SYS_OPEN, a);
}

/* Read exactly n bytes (SYS_READ returns the number of bytes NOT read; all of them at end of input). */
static int read_all(void *buf, uint32_t n)
{
    unsigned char *p = (unsigned char *)buf;
    while (n > 0u) {
        uintptr_t a[3];
        uint32_t left, got;
        a[0] = (uintptr_t)h_in;
        a[1] = (uintptr_t)p;
        a[2] = n;
        left = (uint32_t)fw_semihost(FW_SYS_READ, a);
        if (left >= n) return -1;
        got = n - left;
        p += got;
        n -= got;
    }
    return 0;
}

static void write_all(const void *buf, uint32_t n)
{
    uintptr_t a[3];
    a[0] = (uintptr_t)h_out;
    a[1] = (uintptr_t)buf;
    a[2] = n;
    (void)fw_semihost(FW_SYS_WRITE, a);
}

static void put_u32(unsigned char *b, uint32_t v)
{
    b[0] = (unsigned char)v; b[1] = (unsigned char)(v >> 8); b[2] = (unsigned char)(v >> 16); b[3] = (unsigned char)(v >> 24);
}

static void put_reals(unsigned char *b, const real *v, int n)
{
    const unsigned char *s = (const unsigned char *)v;
    uint32_t i;
    for (i = 0; i < (uint32_t)n * (uint32_t)sizeof(real); ++i) b[i] = s[i];
}

/* One step, measured: counter around step_full, then the stack high-water mark of a painted region. */
static __attribute__((noinline)) int measured_step(robofish_ctrl *c, const real *x, const real *ref, real dt,
                                                   robofish_output *o, uint32_t *ticks, uint32_t *stack)
{
    uint32_t t0, t1, sp = fw_sp();
    volatile uint32_t *w;
    int st;
    for (w = (volatile uint32_t *)(sp - PAINT_BYTES); w < (volatile uint32_t *)sp; ++w) *w = PAINT_WORD;
    t0 = fw_ticks();
    st = robofish_step_full(c, x, ref, dt, o);
    t1 = fw_ticks();
    *ticks = fw_elapsed(t0, t1);
    for (w = (volatile uint32_t *)(sp - PAINT_BYTES); w < (volatile uint32_t *)sp && *w == PAINT_WORD; ++w) {
    }
    *stack = sp - (uint32_t)(uintptr_t)w;
    return st;
}

int main(void)
{
    static robofish_ctrl c;
    static real in[PIL_N_INIT > PIL_N_STEP ? PIL_N_INIT : PIL_N_STEP];
    static unsigned char out[12 + sizeof(real) * PIL_N_REPLY];
    static const uint32_t dims[PIL_N_DIMS] = { ROBOFISH_NX, ROBOFISH_NLAM, ROBOFISH_NREF, ROBOFISH_NP,
                                               ROBOFISH_NK, ROBOFISH_NCFG, ROBOFISH_NTAIL, ROBOFISH_NU,
                                               ROBOFISH_NXI, ROBOFISH_NKI, ROBOFISH_NGOV };
    fw_calibration cal;
    robofish_output o;
    unsigned char hello[4 * (6 + PIL_N_DIMS)];
    int i;

    fw_calibrate(&cal);
    h_in = sh_open(":tt", 0u);  /* "r": stdin */
    h_out = sh_open(":tt", 4u); /* "w": stdout */
    if (h_in < 0 || h_out < 0) return 5;
    put_u32(hello, PIL_MAGIC);
    put_u32(hello + 4, PIL_VERSION);
    put_u32(hello + 8, (uint32_t)sizeof(real));
    for (i = 0; i < PIL_N_DIMS; ++i) put_u32(hello + 12 + 4 * i, dims[i]);
    put_u32(hello + 12 + 4 * PIL_N_DIMS, cal.num);
    put_u32(hello + 16 + 4 * PIL_N_DIMS, cal.den);
    put_u32(hello + 20 + 4 * PIL_N_DIMS, cal.read_overhead);
    write_all(hello, sizeof hello);

    for (;;) {
        unsigned char cmd;
        if (read_all(&cmd, 1u) != 0) return 3;
        if (cmd == 'Q') return 0;
        if (cmd == 'I') {
            const real *p = in, *k = p + ROBOFISH_NP, *ki = k + ROBOFISH_NK, *gov = ki + ROBOFISH_NKI,
                       *cfg = gov + ROBOFISH_NGOV;
            uint32_t law_gov[2];
            int st;
            if (read_all(law_gov, 8u) != 0 || read_all(in, (uint32_t)sizeof(real) * PIL_N_INIT) != 0) return 3;
            if (law_gov[0] > 1u || law_gov[1] > 1u) return 4;
            st = law_gov[0] ? robofish_init_integral(&c, p, k, ki, cfg) : robofish_init(&c, p, k, cfg);
            if (st == ROBOFISH_OK) st = robofish_set_governor(&c, law_gov[1] ? gov : 0);
            put_u32(out, (uint32_t)st);
            write_all(out, 4u);
        } else if (cmd == 'S') {
            const real *x = in, *ref = in + ROBOFISH_NX;
            uint32_t ticks = 0u, stack = 0u;
            unsigned char *b = out + 12;
            int st;
            if (read_all(in, (uint32_t)sizeof(real) * PIL_N_STEP) != 0) return 3;
            st = measured_step(&c, x, ref, in[ROBOFISH_NX + ROBOFISH_NREF], &o, &ticks, &stack);
            put_u32(out, (uint32_t)st);
            put_u32(out + 4, fw_instructions(&cal, ticks));
            put_u32(out + 8, stack);
            put_reals(b, o.tail, ROBOFISH_NTAIL);
            b += sizeof(real) * ROBOFISH_NTAIL;
            put_reals(b, o.u, ROBOFISH_NU);
            b += sizeof(real) * ROBOFISH_NU;
            put_reals(b, o.v, ROBOFISH_NU);
            b += sizeof(real) * ROBOFISH_NU;
            put_reals(b, o.lam_next, ROBOFISH_NLAM);
            b += sizeof(real) * ROBOFISH_NLAM;
            put_reals(b, o.xi_next, ROBOFISH_NXI);
            b += sizeof(real) * ROBOFISH_NXI;
            put_reals(b, &o.eta, 1);
            b += sizeof(real);
            put_reals(b, &o.g, 1);
            write_all(out, sizeof out);
        } else {
            return 4;
        }
    }
}
