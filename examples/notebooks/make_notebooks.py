"""Writes the example notebooks (outputs cleared) from the cells below: edit here, run, commit the .ipynb files.

    .venv/bin/python examples/notebooks/make_notebooks.py

tests/test_notebooks.py executes every notebook and checks that this script's output matches the files.
"""

from __future__ import annotations

import sys
from pathlib import Path

import nbformat

HERE = Path(__file__).resolve().parent
M, C = "markdown", "code"

NOTEBOOKS: dict[str, list[tuple[str, str]]] = {
    "reproduce_one_figure.ipynb": [
        (M, "# Reproduce one figure: Fig. 5 (circle, position error)\n\n"
            "The paper's study in small: the circle of eq. 61, every study controller, a few seeded trials on the "
            "tail-beat-resolved plant (the full study is `robofish reproduce`, docs/runtime.md). Position errors "
            "in cm, times in s."),
        (C, "import matplotlib.pyplot as plt\nimport numpy as np\n\n"
            "from robofish.runtime.experiments import StudyConfig, run_study, summary_markdown\n\n"
            "cfg = StudyConfig(trajectories=(\"circle\",), n_trials=3, duration=60.0, ahead_trials=0)\n"
            "study = run_study(cfg, progress=False)\nprint(summary_markdown(study))"),
        (C, "fig, ax = plt.subplots(figsize=(8, 4.5))\n"
            "for ctrl in cfg.controllers:\n"
            "    rs = [r for r in study.results[(\"circle\", ctrl)] if r.ok]\n"
            "    n = min(r.t_fine.size for r in rs)\n"
            "    E = 100 * np.array([r.position_error()[:n] for r in rs])  # cm\n"
            "    t = rs[0].t_fine[:n]\n"
            "    ax.plot(t, E.mean(axis=0), label=f\"{ctrl} mean ({len(rs)} trials)\")\n"
            "    ax.fill_between(t, E.mean(axis=0) - E.std(axis=0), E.mean(axis=0) + E.std(axis=0), alpha=0.2)\n"
            "for band in (cfg.band, cfg.band2):\n"
            "    ax.axhline(100 * band, color=\"gray\", ls=\":\", lw=1, label=f\"{100 * band:g} cm band\")\n"
            "ax.set_xlabel(\"time $t$ (s)\")\nax.set_ylabel(\"position error $|C - P_r|$ (cm)\")\n"
            "ax.legend(fontsize=8)\nassert all(r.ok for rs in study.results.values() for r in rs)"),
    ],
    "design_trajectory.ipynb": [
        (M, "# Design a trajectory\n\n"
            "A path through waypoints (a C^3 piecewise degree-7 Hermite curve, `trajectories.waypoints`) and one "
            "from any function of time (`trajectories.from_callable`), checked (`check`: non-zero path speed, "
            "finite jets) and tracked by the backstepping law. Positions in m, speeds in m/s."),
        (C, "import numpy as np\n\nfrom robofish.runtime import trajectories as trj\n"
            "from robofish.runtime.scenario import Scenario\n\n"
            "wp = trj.waypoints(points=[[0, 0], [0.6, 0.2], [1.2, -0.1], [1.8, 0.0]], speed=0.02)\n"
            "wp.check(90.0)\nprint(wp.name, wp.params)\nprint(\"jet at t = 10 s:\", np.round(wp.jet(10.0), 4))"),
        (C, "def s_curve(t):\n"
            "    \"\"\"Jets [value, 1st, 2nd, 3rd derivative] of X_r and Y_r (m, m/s, ...) at time t (s): "
            "a slow S.\"\"\"\n"
            "    w = 0.02  # rad/s\n"
            "    x = [0.02 * t, 0.02, 0.0, 0.0]\n"
            "    y = [0.1 * np.sin(w * t), 0.1 * w * np.cos(w * t), "
            "-0.1 * w**2 * np.sin(w * t), -0.1 * w**3 * np.cos(w * t)]\n"
            "    return x, y\n\n"
            "custom = trj.from_callable(s_curve, name=\"s_curve\")\ncustom.check(90.0)\n"
            "res = Scenario(trajectory=custom, controller=\"backstepping\", duration=90.0, seed=1).run()\n"
            "print(res.status, {k: round(v, 4) for k, v in res.metrics().items()})\nres.plot();"),
        (C, "res_wp = Scenario(trajectory=wp, controller=\"backstepping_integral\", duration=90.0, seed=1).run()\n"
            "assert res.ok and res_wp.ok\nres_wp.plot();"),
    ],
    "gain_sweep.ipynb": [
        (M, "# Gain sweep: K_2 on the circle\n\n"
            "Each K_2 gives a gain vector (`make_gains`), its continuous-time conditions (`gain_violations`: the "
            "paper's K_2 = 0.2 violates K_2 K_Ze > 1/4, docs/errata.md) and a closed-loop run on the averaged "
            "plant. `robofish gains` adds the sampled-data margin of one set."),
        (C, "import warnings\n\nfrom robofish import generated as G\n"
            "from robofish.runtime.scenario import Scenario\n\n"
            "rows = []\nfor k2 in (0.2, 0.36, 0.5, 0.8):\n"
            "    with warnings.catch_warnings():\n        warnings.simplefilter(\"ignore\", G.GainConditionWarning)\n"
            "        k = G.make_gains(K_2=k2)\n"
            "        res = Scenario(trajectory=\"circle\", plant=\"averaged\", gains={\"K_2\": k2}, "
            "duration=80.0, seed=3).run()\n"
            "    m = res.metrics()\n"
            "    rows.append((k2, [c for c, _, _ in G.gain_violations(k)], "
            "100 * m[\"final_error\"], m[\"t_converge\"]))\n"
            "print(f\"{'K_2':>5} | {'final error (cm)':>16} | {'t to converge (s)':>17} | violated conditions\")\n"
            "for k2, bad, fe, tc in rows:\n"
            "    print(f\"{k2:5.2f} | {fe:16.3f} | {tc:17.1f} | {', '.join(bad) or '-'}\")\n"
            "assert rows[0][1] and not rows[-1][1]  # K_2 = 0.2 violates K_2 K_Ze > 1/4, K_2 = 0.8 does not"),
        (C, "print(G.GAIN_PRESET_NOTES)\nfor name, k in G.GAIN_PRESETS.items():\n"
            "    print(name, dict(zip(G.GAIN_NAMES, k.round(3))), G.check_gains(k))"),
    ],
    "compare_controllers.ipynb": [
        (M, "# Compare controllers\n\n"
            "The paper's law, the integral variant, the PI baseline and the PI on the tail parameters on one "
            "circle from the same start (paired), on the tail-beat-resolved plant. Errors in cm, times in s."),
        (C, "import warnings\n\nimport matplotlib.pyplot as plt\nimport numpy as np\n\n"
            "from robofish.runtime.result import format_metrics\n"
            "from robofish.runtime.scenario import Scenario\n\n"
            "warnings.simplefilter(\"ignore\")  # the gain-condition warnings: see gain_sweep.ipynb\n"
            "runs = {c: Scenario(trajectory=\"circle\", controller=c, duration=60.0, seed=5).run()\n"
            "        for c in (\"backstepping\", \"backstepping_integral\", \"pi\", \"pi_tail\")}\n"
            "for c, r in runs.items():\n    print(f\"{c:22s} {r.status}: {format_metrics(r.metrics(), 0.05)}\")"),
        (C, "fig, (a, b) = plt.subplots(1, 2, figsize=(13, 4.5))\nfor c, r in runs.items():\n"
            "    a.plot(r.t_fine, 100 * r.position_error(), label=c)\n"
            "    n = r.tail.shape[1]\n    b.step(r.t[:n], np.degrees(r.tail[0]), where=\"post\", label=c)\n"
            "a.set_xlabel(\"time $t$ (s)\")\na.set_ylabel(\"position error $|C - P_r|$ (cm)\")\na.legend()\n"
            "b.set_xlabel(\"time $t$ (s)\")\nb.set_ylabel(r\"tail bias $\\alpha_0$ (deg)\")\nb.legend()\n"
            "assert all(r.ok for r in runs.values())"),
        (C, "r = runs[\"backstepping\"]\nprint([f for f in dir(r) if not f.startswith(\"_\")][:12])\nr.plot();"),
    ],
}


def build(name: str) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    for i, (kind, src) in enumerate(NOTEBOOKS[name]):
        cell = nbformat.v4.new_markdown_cell(src) if kind == M else nbformat.v4.new_code_cell(src)
        cell["id"] = f"cell-{i}"
        nb.cells.append(cell)
    return nb


def text(name: str) -> str:
    return nbformat.writes(build(name)) + "\n"


def main() -> int:
    for name in NOTEBOOKS:
        (HERE / name).write_text(text(name))
        print(f"wrote {HERE / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
