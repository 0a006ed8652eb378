"""The study figures' cheaper drawing (issue 9): the same pixels where promised, ticks only in view, the PNG
compression level reaching Pillow."""

from __future__ import annotations

import io

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.cbook import pts_to_poststep  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from PIL import Image  # noqa: E402

from robofish.runtime import atomic, experiments  # noqa: E402
from robofish.runtime.figure_ticks import InViewLocator, in_view_ticks  # noqa: E402

pytestmark = pytest.mark.usefixtures("quiet_warnings")


def _pixels(fig) -> np.ndarray:
    FigureCanvasAgg(fig).draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


def _panel(x, y):
    fig = Figure(figsize=(4, 3), dpi=80)
    ax = fig.subplots()
    ax.plot(x, y)
    return fig, ax


@pytest.mark.parametrize("lim", [(0.0, 150.0), (-0.33, 0.35), (-47.0, 53.0), (1e-3, 2e-3)])
def test_in_view_locator_draws_the_default_ticks_and_builds_no_others(lim):
    x = np.linspace(*lim, 50)
    ref, ax_ref = _panel(x, np.sin(x))
    new, ax_new = _panel(x, np.sin(x))
    in_view_ticks(new)
    np.testing.assert_array_equal(_pixels(ref), _pixels(new))  # same figure
    for a_ref, a_new in ((ax_ref.xaxis, ax_new.xaxis), (ax_ref.yaxis, ax_new.yaxis)):
        drawn = [t.get_loc() for t in a_ref._update_ticks()]
        assert list(a_new.get_majorticklocs()) == drawn  # exactly the ticks the default locator draws
        assert len(a_new.majorTicks) == len(drawn) < len(a_ref.majorTicks)  # none built outside the view


def test_in_view_locator_caps_the_count_and_stays_in_view():
    fig, ax = _panel(np.linspace(0, 150, 10), np.linspace(-50, 50, 10))
    in_view_ticks(fig, 4, nbins_x=3)
    _pixels(fig)
    for axis, nb in ((ax.xaxis, 3), (ax.yaxis, 4)):
        lo, hi = sorted(axis.get_view_interval())
        locs = axis.get_majorticklocs()
        assert 2 <= len(locs) <= nb + 1 and np.all((locs >= lo) & (locs <= hi))
    assert isinstance(ax.xaxis.get_major_locator(), InViewLocator)


def test_title_at_y1_is_where_matplotlib_puts_it():
    def fig(**title_kw):
        f = Figure(figsize=(3, 2), dpi=80)
        f.subplots().plot([0, 1], [0, 1])
        f.axes[0].set_title("a title", **title_kw)
        return f

    np.testing.assert_array_equal(_pixels(fig()), _pixels(fig(y=1.0)))


def test_step_collection_draws_the_pixels_of_step_lines():
    rng = np.random.default_rng(3)
    t = np.arange(40) * 0.7
    ys = [np.cumsum(rng.normal(size=40)) for _ in range(4)]
    a = Figure(figsize=(4, 3), dpi=90)
    ax = a.subplots()
    for y in ys:
        ax.step(t, y, where="post", lw=0.7, color="tab:red", alpha=0.45)
    b = Figure(figsize=(4, 3), dpi=90)
    bx = b.subplots()
    bx.add_collection(LineCollection([pts_to_poststep(t, y).T for y in ys], lw=0.7, color="tab:red",
                                     alpha=0.45, capstyle="projecting", joinstyle="round"))
    np.testing.assert_array_equal(_pixels(a), _pixels(b))


def test_save_figure_png_writes_savefigs_pixels(tmp_path, monkeypatch):
    """A PNG with only ``dpi`` goes through ``render_png`` + ``png_bytes`` (not Pillow), with savefig's pixels;
    with other options (here ``pil_kwargs``) through ``savefig``, and the caller's compression reaches Pillow."""
    fig, _ = _panel(np.linspace(0, 1, 50), np.linspace(0, 1, 50) ** 2)
    seen = []
    real = Image.Image.save

    def spy(self, fp, format=None, **params):
        seen.append(params.get("compress_level"))
        return real(self, fp, format, **params)

    monkeypatch.setattr(Image.Image, "save", spy)
    p1 = atomic.save_figure(tmp_path / "a.png", fig, dpi=80)
    p6 = atomic.save_figure(tmp_path / "b.png", fig, dpi=80, pil_kwargs={"compress_level": 6})  # caller wins
    p0 = atomic.save_figure(tmp_path / "c.png", fig)  # rcParams' dpi
    assert seen == [6]
    assert p1.read_bytes() == atomic.png_bytes(atomic.render_png(fig, 80), 1)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=80)
    want = np.asarray(Image.open(buf))
    a, b = np.asarray(Image.open(p1)), np.asarray(Image.open(p6))
    np.testing.assert_array_equal(a, want[..., : a.shape[2]])  # RGB of savefig's opaque RGBA
    np.testing.assert_array_equal(b, want)
    assert np.all(want[..., 3] == 255)
    buf0 = io.BytesIO()
    fig.savefig(buf0, format="png")
    assert np.asarray(Image.open(p0)).shape[:2] == np.asarray(Image.open(buf0)).shape[:2]


def test_trajectory_figure_builds_only_the_panels_it_draws():
    cfg = experiments.StudyConfig(trajectories=("circle",), controllers=("backstepping", "pi", "pi_tail"),
                                  n_trials=1, duration=3.0, ahead_trials=0)
    results = {("circle", c): [cfg.scenario("paper", "circle", c, 0).run()] for c in cfg.controllers}
    study = experiments.StudyResult(config=cfg, results=results, wall_time=0.0)
    fig = experiments._trajectory_figure(study, "circle", list(cfg.controllers))
    assert len(fig.axes) == 3 and all(ax.get_visible() for ax in fig.axes)
    assert [ax.get_subplotspec().get_geometry()[:2] for ax in fig.axes] == [(2, 2)] * 3
    fig = experiments._inputs_figure(study, "circle", list(cfg.controllers))
    assert len(fig.axes) == 9 and all(len(ax.collections) == 1 for ax in fig.axes[:6])
    _pixels(fig)
    assert all(len(ax.yaxis.get_majorticklocs()) <= 5 for ax in fig.axes)


def test_render_png_has_the_pixels_of_savefig(tmp_path):
    """The study writes PNGs from Agg's pixels (atomic.render_png + write_png): the same pixels as savefig's
    RGBA PNG at the same dpi, as RGB when opaque; a figure with transparent pixels keeps its alpha channel."""
    fig, ax = _panel(np.linspace(0, 1, 200), np.linspace(0, 1, 200) ** 3)
    ax.set_title("α₀ (deg)")
    ax.legend(["a line"], loc="upper left")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=97)
    ref = np.asarray(Image.open(buf).convert("RGBA"))
    path = atomic.write_png(tmp_path / "f.png", atomic.render_png(fig, 97))
    got = Image.open(path)
    assert got.mode == "RGB" and fig.dpi == 80  # the figure's own dpi is restored
    np.testing.assert_array_equal(np.asarray(got.convert("RGBA")), ref)
    fig.patch.set_alpha(0.0)
    see_through = atomic.render_png(fig, 50)
    assert see_through.shape[2] == 4 and see_through[..., 3].min() < 255


@pytest.mark.parametrize("shape", [(1, 1, 3), (7, 5, 4), (300, 211, 3), (64, 129, 4)])
def test_png_bytes_round_trip_through_pillow(shape):
    """atomic.png_bytes is a valid, lossless PNG for RGB and RGBA of any size (Pillow reads it back exactly,
    CRCs checked), at every compression level; bad input is refused."""
    rng = np.random.default_rng(sum(shape))
    a = rng.integers(0, 256, shape, dtype=np.uint8)
    a[: shape[0] // 2] = 255  # flat rows as in a figure, and noise
    for level in (0, 1, 9):
        im = Image.open(io.BytesIO(atomic.png_bytes(a, level)))
        im.load()
        assert im.mode == ("RGB" if shape[2] == 3 else "RGBA")
        np.testing.assert_array_equal(np.asarray(im), a)
    for bad in (a.astype(np.uint16), a[..., :2], a[0], np.zeros((0, 4, 3), np.uint8)):
        with pytest.raises(ValueError, match="PNG pixels"):
            atomic.png_bytes(bad)


def test_save_figure_keeps_the_canvas_and_follows_savefig_settings(tmp_path):
    """A pyplot figure keeps its canvas and manager; a user's savefig rcParams (here a tight bbox) send the PNG
    through savefig, so the file is what savefig writes; dpi=None means savefig's default, as in savefig."""
    import matplotlib as mpl
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(2, 1.5))
    fig.add_subplot().plot([0, 1], [0, 1])
    canvas, manager = fig.canvas, fig.canvas.manager
    p = atomic.save_figure(tmp_path / "a.png", fig, dpi=50)
    assert fig.canvas is canvas and fig.canvas.manager is manager
    assert np.asarray(Image.open(p)).shape[:2] == (75, 100)
    with mpl.rc_context({"savefig.bbox": "tight"}):
        q = atomic.save_figure(tmp_path / "b.png", fig, dpi=50)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=50)
    np.testing.assert_array_equal(np.asarray(Image.open(q)), np.asarray(Image.open(buf)))
    assert np.asarray(Image.open(q)).shape[:2] != (75, 100)
    r = atomic.save_figure(tmp_path / "c.png", fig, dpi=None)
    assert Image.open(r).size == Image.open(atomic.save_figure(tmp_path / "d.png", fig)).size
    plt.close(fig)
