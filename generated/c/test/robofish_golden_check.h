/* GENERATED FILE - DO NOT EDIT.
 * Rendered from templates/c/robofish_golden_check.h.jinja by derivation/codegen/c_api.py (robofish).
 *
 * The golden-vector metric, shared by the host harness (robofish_test_harness.c) and the test firmware
 * (robofish_fw_main.c): one tolerance table and one NaN rule (test code, header-only, static functions).
 * Tolerances: derivation/codegen/api_tables.py TOLERANCES, the one source (also embedded/golden.py and the PIL
 * comparison). Per element err = |c - e| / max(|e|, floor): relative, with an absolute floor, computed in double.
 * NaN is never close to a number: err = 0 if both are NaN, +inf if only one is.
 */
#ifndef ROBOFISH_GOLDEN_CHECK_H
#define ROBOFISH_GOLDEN_CHECK_H

#include <math.h>

#include "robofish.h"

#ifdef ROBOFISH_FLOAT32
#define TOL_SET_TAIL 0.0001
#define TOL_SET 0.0001
#define FLOOR_TAIL 0.001
#define FLOOR_OTHER 0.001
#else
#define TOL_SET_TAIL 1e-12
#define TOL_SET 1e-12
#define FLOOR_TAIL 1e-09
#define FLOOR_OTHER 0.001
#endif
#ifndef ROBOFISH_TOL
#define ROBOFISH_TOL TOL_SET
#endif
#ifndef ROBOFISH_TOL_TAIL
#define ROBOFISH_TOL_TAIL TOL_SET_TAIL
#endif
#define INIT_ERRORS (ROBOFISH_ERR_PARAM | ROBOFISH_ERR_GAIN | ROBOFISH_ERR_CFG)

/* |c - e| / max(|e|, floor); 0 if both are NaN, +inf if only one is (inline: no warning where unused) */
static inline double rel_err(double c, double e, double floor)
{
    double s = fabs(e) > floor ? fabs(e) : floor;
    if (isnan(c) || isnan(e)) return (isnan(c) && isnan(e)) ? 0.0 : HUGE_VAL;
    return fabs(c - e) / s;
}

#endif /* ROBOFISH_GOLDEN_CHECK_H */
