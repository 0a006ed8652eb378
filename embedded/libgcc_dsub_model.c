/* A C transcription of libgcc's Arm soft-double addition (libgcc/config/arm/ieee754-df.S, __adddf3 / __aeabi_dsub,
 * GCC 12.2 as linked by arm-none-eabi-gcc, unchanged in GCC's current source) for the operands of the soft-double
 * probe of embedded/run_pil.py: 1.0 - b with b in [2^-e, 2^(1-e)), e = 1..63 (x normal and larger, a subtraction).
 * Register by register, 32-bit words as in the routine; only the paths these operands take are written out.
 * Not generated: support code of `make pil` (run_pil.softdouble_model), built and run on the host.
 *
 * What it shows: for an exponent difference d > 32 the routine keeps the bits of yl (the low word of the shifted
 * operand) only as one sticky bit (`cmp yl, #1; orrcs ip, ip, #2`). With d = 33 exactly, the guard word ip then
 * holds one real bit; a subtraction whose result needs the one-bit left normalisation (Lad_a) shifts that bit into
 * the mantissa, and the new rounding bit, which is the top bit of yl, has been lost (0): the result is rounded down,
 * one ulp low, whenever that bit was 1 (e.g. 1.0 - 0x1.58f5349ab9317p-33 -> 0x1.fffffffea70acp-1, IEEE ...ad).
 * For d >= 34 ip holds at least two real bits, for d <= 32 all of them, so only d = 33 is affected.
 * Output: one line "e hash" per e (the probe's FNV-1a hash of the 2000 results); with an argument, the host's IEEE
 * subtraction instead of the model (the probe's host reference).
 */
#include <stdio.h>
#include <stdint.h>
#include <string.h>
/* 1.0 - b through the steps of libgcc's ieee754-df.S __adddf3 (x = 1.0 > b > 0, normal, subtraction). */
static uint64_t dsub_libgcc(uint64_t X, uint64_t B)
{
    uint32_t xh = (uint32_t)(X >> 32), xl = (uint32_t)X, yh = (uint32_t)(B >> 32) ^ 0x80000000u, yl = (uint32_t)B;
    uint32_t r4 = (xh << 1) >> 21, r5 = ((yh << 1) >> 21), ip, lr, c, r;
    uint64_t Y;
    int32_t d = (int32_t)r4 - (int32_t)r5; /* x has the larger exponent here */
    if (d > 54) return X;
    r5 = (uint32_t)d;
    xh = 0x00100000u | ((xh << 12) >> 12);
    yh = 0x00100000u | ((yh << 12) >> 12);
    Y = -(((uint64_t)yh << 32) | yl); /* negs yl; sbc yh, yh, yh, lsl #1 */
    yh = (uint32_t)(Y >> 32); yl = (uint32_t)Y;
    r4 -= 1;
    if (r5 <= 32) {
        lr = 32 - r5;
        ip = lr >= 32 ? 0 : yl << lr;
        r = xl + (r5 >= 32 ? 0 : yl >> r5); c = r < xl; xl = r; xh += c;
        r = xl + (lr >= 32 ? 0 : yh << lr); c = r < xl; xl = r;
        xh = xh + (uint32_t)((int32_t)yh >> r5) + c;
    } else {
        r5 -= 32; lr = 32 - r5;          /* sub r5, r5, #32; add lr, lr, #32 */
        c = yl >= 1u;                    /* cmp yl, #1 */
        ip = yh << lr;
        if (c) ip |= 2u;                 /* the bits of yl: one sticky bit */
        r = xl + (uint32_t)((int32_t)yh >> r5); c = r < xl; xl = r;
        xh = xh + (uint32_t)((int32_t)yh >> 31) + c;
    }
    if (xh & 0x80000000u) return 0;      /* not reached for 1.0 - b */
    if (xh < 0x00100000u) {              /* Lad_a: one left shift */
        uint32_t c1 = ip >> 31, c2;
        ip <<= 1;
        c2 = xl >> 31; xl = (xl << 1) | c1;
        xh = (xh << 1) | c2;
        r4 -= 1;
        while (!(xh & 0x00100000u)) {    /* Lad_l (exact results only: no rounding there) */
            xh = (xh << 1) | (xl >> 31); xl <<= 1; r4 -= 1;
        }
    } else if (xh >= 0x00200000u) return 0; /* not reached for 1.0 - b */
    /* Lad_e: round with the MSB of ip, ties to even */
    c = ip >= 0x80000000u;
    if (ip == 0x80000000u) c = xl & 1u;
    r = xl + c; c = r < xl; xl = r;
    xh = xh + (r4 << 20) + c;
    return ((uint64_t)xh << 32) | xl;
}
static uint64_t s = 88172645463325252ull;
static uint64_t rnd(void) { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return s; }
int main(int argc, char **argv)
{
    int i, e, ieee = argc > 1;
    (void)argv;
    for (e = 1; e < 64; ++e) {
        uint64_t h = 1469598103934665603ull;
        for (i = 0; i < 2000; ++i) {
            uint64_t u = ((uint64_t)(1023 - e) << 52) | (rnd() & 0xFFFFFFFFFFFFFull), r;
            if (ieee) { volatile double one = 1.0, b; double dd; memcpy((void *)&b, &u, 8); dd = one - b; memcpy(&r, &dd, 8); }
            else r = dsub_libgcc(0x3FF0000000000000ull, u);
            h = (h ^ r) * 1099511628211ull;
        }
        printf("%d %08lx%08lx\n", e, (unsigned long)(h >> 32), (unsigned long)(h & 0xFFFFFFFFu));
    }
    printf("0 %016llx\n", (unsigned long long)dsub_libgcc(0x3FF0000000000000ull, 0x3DE58F5349AB9317ull)); /* the PIL case */
    return 0;
}
