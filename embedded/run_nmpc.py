"""``make nmpc-c`` / ``make nmpc-embedded``: the generated NMPC C on the host and on an embedded target.

1. Cases: one closed-loop run of the CasADi NMPC (``rti`` by default; the paper's circle, resolved plant, seed
   2019) records every step's inputs (observer, initial stage, solver); the expected plan of each case comes from
   the CasADi solver the C is generated from (``NMPCCode.solver_function``: MX, not expanded); the step the runtime
   applied (expanded SX) is reported beside it.
2. C: ``runtime/nmpc_c.generate_sources`` (double and float32) into build/nmpc/<stem>/, with nmpc_cases.c/.h.
3. Host: embedded/nmpc_fw.c with -DNMPC_HOST at -O2 (strict warnings), every case ``--reps`` times: agreement
   and ns per step (median, p99, max over all calls).
4. Target (``--target m4f|m3|rv32``; needs the cross toolchain): the same harness as firmware (generated startup,
   linker script, semihosting printf), run under QEMU -icount shift=0: instructions per step, stack high-water mark,
   the NMPC's linked text+rodata (map file, --gc-sections) and its static RAM (solver work arrays and I/O buffers),
   beside the backstepping step's figures from build/embedded/report_<target>.json when `make embedded` ran.
Writes build/nmpc/report_host.json / report_<target>.txt/.json. Exit 1 when a case fails: double must agree with
CasADi to 1e-9 rad; float32 is reported only (a float32 step that raises an error still fails).
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
from unittest import mock

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import targets as T  # noqa: E402
from _common import ROOT, STRICT, Timer, log, need_tool, parse_number, run  # noqa: E402

from robofish.runtime import nmpc_c as C  # noqa: E402
from robofish.runtime import nmpc_ocp as O  # noqa: E402

DEFAULT_BUILD = ROOT / "build" / "nmpc"
GEN_C = ROOT / "generated" / "c"  # its test/: robofish_fw_port.h, startup and linker script of the test firmware
HARNESS = ROOT / "embedded" / "nmpc_fw.c"
# rad, max |a_0 - a_0(CasADi)| of one step at the recorded inputs. float32 is measured and reported, not checked:
# CasADi's qrqp in float32 is not a usable NMPC (in closed loop it returns out-of-box and NaN steps; docs/nmpc.md).
TOL = {"double": 1e-9, "float32": float("inf")}


def record_cases(code: C.NMPCCode, trajectory: str = "circle", seed: int = 2019, duration: float = 150.0) -> dict:
    """Solver inputs of every step of one closed-loop run (resolved plant), and the plans of both solvers."""
    from robofish import generated as G
    from robofish.runtime import nmpc as NM
    from robofish.runtime.scenario import Scenario

    rec: dict = {k: [] for k in ("xhat", "aprev", "lag", "dt", "d", "w0", "P", "w_runtime", "obs_on", "xprev",
                                 "abefore", "lagprev", "dprev")}

    class Recorder(NM.NMPCController):
        def _solve(self, w0, lam_g0, lam_x0, P):
            out, stats = super()._solve(w0, lam_g0, lam_x0, P)
            rec["w0"].append(w0.copy())
            rec["P"].append(P.copy())
            rec["w_runtime"].append(out["x"].copy())
            return out, stats

    stage = {}

    class RecordingController(Recorder):
        def __init__(self, *args, **kw):
            super().__init__(*args, **kw)
            inner = self._initial_stage

            def recording_stage(x_hat, a_prev, lag, dt, p, d):
                for k, v in (("xhat", x_hat), ("aprev", a_prev), ("lag", lag), ("dt", dt), ("d", d)):
                    rec[k].append(np.array(v, dtype=float).copy())
                stage["p"] = np.array(p, dtype=float)
                return inner(x_hat, a_prev, lag, dt, p, d)

            self._initial_stage = recording_stage
            observer = self._disturbance

            def recording_observer(x_hat, x_prev, a_before, a_prev, lag_prev, lag, dt, p, d, gain, mask):
                rec["obs_on"][-1] = 1.0
                for k, v in (("xprev", x_prev), ("abefore", a_before), ("lagprev", lag_prev), ("dprev", d)):
                    rec[k][-1] = np.array(v, dtype=float).copy()
                stage["gain"], stage["mask"] = float(gain), np.array(mask, dtype=float)
                return observer(x_hat, x_prev, a_before, a_prev, lag_prev, lag, dt, p, d, gain, mask)

            self._disturbance = recording_observer

        def step(self, t, x_hat, ref, dt):
            rec["obs_on"].append(0.0)  # filled by the observer when it runs at this update
            rec["xprev"].append(np.zeros(6))
            rec["abefore"].append(np.zeros(2))
            rec["lagprev"].append(0.0)
            rec["dprev"].append(self.d.copy())
            return super().step(t, x_hat, ref, dt)

    opts = {"horizon": code.horizon, "solver": code.solver, "n_rk4": code.n_rk4, "max_iter": code.max_iter,
            "tol": code.tol, "qpsol": code.qpsol}
    with mock.patch.object(NM, "NMPCController", RecordingController):  # build_nmpc makes the recorder
        res = Scenario(trajectory=trajectory, controller="nmpc", gains=opts, seed=seed, duration=duration).run()
    if not res.ok:
        raise SystemExit(f"recording run failed: {res.fail_cause}")
    out = {k: np.array(v) for k, v in rec.items()}
    out["pmodel"] = stage["p"]
    out["gain"], out["mask"] = stage.get("gain", 0.0), stage.get("mask", np.zeros(6))
    cfg = G.make_cfg(dt=float(out["dt"][0]))
    out["lbx"], out["ubx"] = O.bounds(code.horizon, cfg)
    # expected: the CasADi solver the C is generated from (MX), at the same inputs
    S = code.solver_function()
    exp = []
    for i in range(len(out["w0"])):
        lb, ub = out["lbx"].copy(), out["ubx"].copy()
        z0 = np.asarray(O.initial_stage(code.n_rk4)(out["xhat"][i], out["aprev"][i], out["lag"][i], out["dt"][i],
                                                   out["pmodel"], out["d"][i])).ravel()
        lb[:O.NZ] = ub[:O.NZ] = z0
        exp.append(np.asarray(S(x0=out["w0"][i], p=out["P"][i], lbx=lb, ubx=ub, lbg=0, ubg=0)["x"]).ravel())
    out["w_expected"] = np.array(exp)
    return out


def _c_values(a: np.ndarray) -> str:
    a = np.asarray(a, dtype=float)
    if a.ndim > 1:
        return "{" + ",\n".join(_c_values(row) for row in a) + "}"
    return "{" + ", ".join("-INFINITY" if v == -np.inf else "INFINITY" if v == np.inf else float(v).hex()
                           for v in a.ravel()) + "}"


def _c_array(name: str, a: np.ndarray) -> str:
    dims = "".join(f"[{n}]" for n in np.shape(a))
    return f"const casadi_real {name}{dims} = {_c_values(a)};\n"


def write_cases(cases: dict, idx: list[int], out: pathlib.Path, header: str) -> None:
    """nmpc_cases.h/.c for the harness: the cases ``idx`` (hex floats, exact in double)."""
    nw, npar = cases["w0"].shape[1], cases["P"].shape[1]
    ng = O.NZ * ((nw - O.NZ) // O.STRIDE)
    sel = {k: cases[k][idx] for k in ("xhat", "aprev", "lag", "dt", "d", "w0", "P", "w_expected", "obs_on", "xprev",
                                      "abefore", "lagprev", "dprev")}
    h = [f"/* Written by embedded/run_nmpc.py: {len(idx)} recorded NMPC steps. */", "#ifndef NMPC_CASES_H",
         "#define NMPC_CASES_H", f"#define NC_N {len(idx)}", f"#define NC_NW {nw}", f"#define NC_NZ {O.NZ}",
         f"#define NC_NP {npar}", f"#define NC_NG {ng}", f"#define NC_P_D {O.ParamLayout(1).slices()['d'].start}"]
    decl = {"xhat": "[NC_N][6]", "aprev": "[NC_N][2]", "lag": "[NC_N]", "dt": "[NC_N]", "d": "[NC_N][6]",
            "w0": "[NC_N][NC_NW]", "P": "[NC_N][NC_NP]", "w_expected": "[NC_N][NC_NW]", "obs_on": "[NC_N]",
            "xprev": "[NC_N][6]", "abefore": "[NC_N][2]", "lagprev": "[NC_N]", "dprev": "[NC_N][6]"}
    h += [f"extern const casadi_real nc_{k}{d};" for k, d in decl.items()]
    h += ["extern const casadi_real nc_pmodel[16];", "extern const casadi_real nc_lbx[NC_NW];",
          "extern const casadi_real nc_ubx[NC_NW];", "extern const casadi_real nc_zero_g[NC_NG];",
          "extern const casadi_real nc_gain;", "extern const casadi_real nc_mask[6];", "#endif", ""]
    (out / "nmpc_cases.h").write_text("\n".join(h))
    c = ["/* Written by embedded/run_nmpc.py (expected plans: the CasADi solver the C is generated from). */\n",
         "#include <math.h>\n", f'#include "{header}"\n', '#include "nmpc_cases.h"\n']
    c += [_c_array(f"nc_{k}", v) for k, v in sel.items()]
    c += [_c_array("nc_pmodel", cases["pmodel"]), _c_array("nc_lbx", cases["lbx"]), _c_array("nc_ubx", cases["ubx"]),
          _c_array("nc_zero_g", np.zeros(ng)), _c_array("nc_mask", cases["mask"]),
          f"const casadi_real nc_gain = {float(cases['gain']).hex()};\n"]
    (out / "nmpc_cases.c").write_text("".join(c))


def _defines(code: C.NMPCCode, precision: str, stem: str) -> list[str]:
    tol = "INFINITY" if TOL[precision] == float("inf") else repr(TOL[precision])
    return [f'-DNMPC_HEADER="{stem}.h"', f"-DNMPC_FN={code.function_name}", f"-DNMPC_TOL={tol}"]


# CasADi's generated C does not compile warning-free under the project's strict flags (unused parameters and
# variables, sign comparisons); these are relaxed for it only, the harness keeps the strict set.
GENERATED_RELAX = ["-Wno-unused-parameter", "-Wno-unused-function", "-Wno-unused-variable",
                   "-Wno-unused-but-set-variable", "-Wno-sign-compare", "-Wno-pedantic"]


def _compile_all(cc: str, arch: list[str], opt: str, code: C.NMPCCode, precision: str, d: pathlib.Path,
                 out: pathlib.Path, extra: list[str]) -> list[pathlib.Path]:
    """Objects of the generated NMPC C (float32: the libm mapping and single-precision constants), the cases
    and the harness."""
    stem = code.stem(precision)
    common = [*arch, opt, *STRICT, *_defines(code, precision, stem), f"-I{d}", *extra]
    jobs = [(d / f"{stem}.c", [*GENERATED_RELAX, *(C.F32_FLAGS if precision == "float32" else ())]),
            (d / "nmpc_cases.c", []), (HARNESS, [])]
    objs = []
    for src, flags in jobs:
        o = out / f"{src.stem}.o"
        run([cc, *common, *flags, "-c", str(src), "-o", str(o)], cwd=d)
        objs.append(o)
    return objs


def parse(text: str) -> dict:
    out: dict = {"time": [], "instr": []}
    for line in text.splitlines():
        key, *kv = line.split()
        vals = {k: parse_number(v) for k, v in (x.split("=", 1) for x in kv if "=" in x)}
        if key == "NMPC_TIME":
            out["time"].append(vals["ns"])
        elif key == "NMPC_INSTR":
            out["instr"].append(vals["instr"])
        elif key.startswith("NMPC_"):
            out[key] = kv[0] if key == "NMPC_RESULT" else vals
    return out


def stats(v: list[float]) -> dict:
    a = np.asarray(v, dtype=float)
    return {"n": int(a.size), "median": float(np.median(a)), "p99": float(np.percentile(a, 99)), "max": float(a.max()),
            "mean": float(a.mean())} if a.size else {"n": 0}


def prepare(code: C.NMPCCode, precision: str, cases: dict, idx: list[int], build: pathlib.Path) -> pathlib.Path:
    d = (build / code.stem(precision)).resolve()
    d.mkdir(parents=True, exist_ok=True)
    src = C.generate_sources(code, d, precision, int32=True)  # 32-bit indices, as on the MCU
    write_cases(cases, idx, d, src.with_suffix(".h").name)
    return d


def host(code: C.NMPCCode, precision: str, cases: dict, build: pathlib.Path, reps: int, opt: str = "-O2") -> dict:
    """Compile and run the host harness; agreement and ns per step."""
    idx = list(range(len(cases["w0"])))
    d = prepare(code, precision, cases, idx, build)
    exe = d / "nmpc_host"
    objs = _compile_all("cc", [], opt, code, precision, d, d, ["-D_POSIX_C_SOURCE=199309L", "-DNMPC_HOST",
                                                                f"-DNMPC_REPS={reps}"])
    run(["cc", *[str(o) for o in objs], "-lm", "-o", str(exe)], cwd=d)
    p = run([str(exe)], check=False, timeout=600)
    r = parse(p.stdout)
    r.update(rc=p.returncode, precision=precision, opt=opt, ns_per_step=stats(r.pop("time")), cases=len(idx))
    r.pop("instr")
    if p.returncode:
        log(p.stdout[-2000:])
    return r


def target(code: C.NMPCCode, precision: str, cases: dict, build: pathlib.Path, tg: T.Target, n_cases: int,
           opt: str, timeout: float) -> dict:
    """Cross-compile the firmware, run it under QEMU: instructions, stack, text, RAM."""
    from run_embedded import map_contribution, qemu, sizes

    for tool, pkg in tg.tools():
        need_tool(tool, pkg)
    n = len(cases["w0"])
    idx = sorted({int(round(i)) for i in np.linspace(0, n - 1, n_cases)})
    d = prepare(code, precision, cases, idx, build)
    out = d / f"{tg.name}_{opt.lstrip('-')}"
    out.mkdir(exist_ok=True)
    stem = code.stem(precision)
    objs = _compile_all(tg.cc, list(tg.arch), opt, code, precision, d, out,
                        ["-ffunction-sections", "-fdata-sections", "-fno-math-errno", f"-I{GEN_C / 'test'}"])
    objs += tg.startup_objects(run, GEN_C, out, opt, stdio=True)
    elf = out / f"nmpc_{tg.name}.elf"
    run([tg.cc, *tg.link_flags(GEN_C, stdio=True), f"-Wl,-Map={out / 'nmpc.map'}", *[str(o) for o in objs], "-lm",
         "-o", str(elf)])
    with Timer() as t:
        rc, text = qemu(tg, elf, timeout)
    (out / "qemu.log").write_text(text)
    r = parse(text)
    solver_obj = out / f"{stem}.o"
    r.update(rc=rc, precision=precision, opt=opt, target=tg.name, cases=len(idx), qemu_seconds=round(t.s, 1),
             instructions=stats(r.pop("instr")), object=sizes(tg, [solver_obj])[solver_obj.name],
             linked=map_contribution(out / "nmpc.map", {solver_obj.name}), firmware=sizes(tg, [elf])[elf.name])
    r.pop("time")
    if rc:
        log(text[-2000:])
    return r


def _backstepping(build_embedded: pathlib.Path, tg: str) -> dict | None:
    f = build_embedded / f"report_{tg}.json"
    if not f.exists():
        return None
    rep = json.loads(f.read_text())["results"]
    out = {}
    for key in ("float32 -O2", "double -O2"):
        r = rep.get(key)
        if r:
            out[key] = {
                "instr_mean": r["qemu"].get("FW_STEP", {}).get("mean_instr"),
                "instr_max": r["qemu"].get("FW_STEP", {}).get("max_instr"),
                "text": r["linked_controller"]["text"],
                "stack": max(r["qemu"].get("FW_STACK", {}).get("step_full_max_bytes", 0), r["stack_static"]["bytes"]),
            }
    return out


def report_text(code: C.NMPCCode, results: list[dict], backstepping: dict | None) -> str:
    L = [f"generated NMPC C: {code.function_name}, N = {code.horizon}, sqpmethod + qrqp, "
         f"CasADi {C.ca.CasadiMeta.version()}"]
    for r in results:
        where = r.get("target", "host")
        ag = r.get("NMPC_AGREE", {})
        mem = r.get("NMPC_MEMORY", {})
        L.append(
            f"[{where} {r['precision']} {r['opt']}] result {r.get('NMPC_RESULT')} (rc {r['rc']}), {ag.get('cases')} "
            "cases, "
            f"max |a_0 - CasADi| {ag.get('max_err_tail')} rad (tol {ag.get('tol_tail')}), plan {ag.get('max_err_plan')}"
        )
        if "ns_per_step" in r:
            s = r["ns_per_step"]
            L.append(
                f"  host ns/step: median {s['median']:.0f} p99 {s['p99']:.0f} max {s['max']:.0f} over {s['n']} calls"
            )
        if "instructions" in r:
            s = r["instructions"]
            st = r.get("NMPC_STACK", {})
            L.append(
                f"  instructions/step: mean {s.get('mean', 0):.0f} max {s.get('max', 0):.0f} over {s.get('n')} steps; "
                f"stack {st.get('max_bytes')} B; linked NMPC text+rodata {r['linked']['text']} B (object "
                f"{r['object']['text']} B); "
                f"firmware text {r['firmware']['text']} B; QEMU {r['qemu_seconds']} s"
            )
        L.append(
            f"  static RAM: solver work {mem.get('work_bytes')} B + int work {mem.get('iwork_bytes')} B + pointers "
            f"{mem.get('ptr_bytes')} B; step I/O buffers {mem.get('io_bytes')} B"
        )
    if backstepping:
        for k, b in backstepping.items():
            L.append(
                f"backstepping step ({k}, make embedded): instructions mean {b['instr_mean']} max {b['instr_max']}, "
                f"text {b['text']} B, stack {b['stack']} B"
            )
    return "\n".join(L)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", type=pathlib.Path, default=DEFAULT_BUILD)
    ap.add_argument("--horizon", type=int, default=O.DEFAULT_HORIZON)
    ap.add_argument("--solver", default="rti", choices=C.CODEGEN_SOLVERS)
    ap.add_argument("--duration", type=float, default=150.0, help="length of the recorded run (s)")
    ap.add_argument("--reps", type=int, default=5, help="host repetitions per case")
    ap.add_argument("--target", default=None, help="also run on this embedded target (m4f, m3, rv32)")
    ap.add_argument(
        "--target-cases", type=int, default=24, help="recorded steps run on the target (spread over the run)"
    )
    ap.add_argument("--precision", default="both", choices=("double", "float32", "both"))
    ap.add_argument("--timeout", type=float, default=900.0)
    ap.add_argument("--opt", default="-O2", help="optimisation level of the target build (reports use -O2)")
    ap.add_argument("--no-host", action="store_true", help="skip the host runs (target only)")
    a = ap.parse_args(argv)
    code = C.NMPCCode(horizon=a.horizon, solver=a.solver)
    build = a.build.resolve()
    build.mkdir(parents=True, exist_ok=True)
    log(f"recording {a.duration:g} s of closed loop with the CasADi NMPC ({code.solver}, N = {code.horizon}) ...")
    cases = record_cases(code, duration=a.duration)
    diff = float(np.max(np.abs(cases["w_expected"] - cases["w_runtime"])))
    log(f"  {len(cases['w0'])} steps; max |plan(MX solver) - plan(runtime, expanded)| = {diff:.3g}")
    precisions = ("double", "float32") if a.precision == "both" else (a.precision,)
    results = [] if a.no_host else [host(code, prec, cases, build, a.reps) for prec in precisions]
    name = "host"
    if a.target:
        tg = T.get(a.target)
        results += [target(code, prec, cases, build, tg, a.target_cases, a.opt, a.timeout) for prec in precisions]
        name = tg.name
    text = report_text(code, results, _backstepping(ROOT / "build" / "embedded", a.target or "m4f"))
    text += (
        f"\nmax |plan(MX solver) - plan(runtime, expanded SX)| over the {len(cases['w0'])} recorded steps: {diff:.3g}"
    )
    log(text)
    (build / f"report_{name}.txt").write_text(text + "\n")
    (build / f"report_{name}.json").write_text(
        json.dumps(
            {
                "code": code.__dict__,
                "results": results,
                "backstepping": _backstepping(ROOT / "build" / "embedded", a.target or "m4f"),
                "mx_vs_runtime": diff,
            },
            indent=1,
            default=str,
        )
        + "\n"
    )
    ok = all(r["rc"] == 0 and r.get("NMPC_RESULT") == "PASS" for r in results)  # float32: solver errors only
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
