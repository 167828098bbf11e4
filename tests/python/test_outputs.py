"""Files people look at: the animation's timing and labels, the trajectory plot, the step
log, the worst-worlds and campaign plots, and the command line's help texts."""

from __future__ import annotations

import argparse
import csv
import math

import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

from harmonav import nav
from harmonav.cli.bench import plot_worst
from harmonav.cli.main import build_parser
from harmonav.experiments.plots import plot_boxes, plot_convergence
from harmonav.nav.plots import PANEL_LABELS, frame_delays, plot_trajectory, write_animation, write_steps_csv
from harmonav.robot import WheelAction
from harmonav.sim import Pose


@pytest.fixture(scope="module")
def run():
    world = nav.World(name="simple", start=Pose(x=0.0, y=0.0, phi=math.pi / 2), goal=np.array([0.2, 3.5]))
    world.obstacles = [nav.Obstacle(shape=nav.Shape.cylinder, position=np.array([0.1, 1.7]), radius=0.2)]
    cfg = nav.default_config(robot_width=0.35)
    cfg.look.record_frames_every = 1
    result = nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()
    assert result.success, result.message
    return world, result


def test_gif_frame_delays_follow_the_run_at_the_stated_speedup(run, tmp_path):
    world, result = run
    looks = [look for look in result.looks_log if look.frame is not None]
    assert len(looks) >= 3
    for speedup in (1.0, 4.0):
        path = tmp_path / f"run{speedup:g}.gif"
        assert write_animation(world, result, path, speedup=speedup) == len(looks)
        with Image.open(path) as gif:
            durations = []
            for k in range(gif.n_frames):
                gif.seek(k)
                durations.append(gif.info["duration"])  # [ms]
        assert len(durations) == len(looks)
        assert min(durations) >= 20
        expected = (result.time - looks[0].t) / speedup * 1000.0
        assert sum(durations) == pytest.approx(expected, abs=10 + 20 * sum(d <= 20 for d in durations))
        # each frame stands for its own look-to-look interval
        np.testing.assert_allclose(
            np.array(durations) / 1000.0, np.maximum(frame_delays(result, speedup=speedup), 0.02), atol=0.011
        )
    with pytest.raises(ValueError, match="speedup"):
        frame_delays(result, speedup=0.0)


def test_animation_panels_are_labelled(run):
    from harmonav.nav.plots import animation_frames

    world, result = run
    frame = next(animation_frames(world, result, speedup=4.0))
    header, strip = frame[:22], frame[22:42]  # the time line, then the panel labels
    assert (header < 128).any() and (strip < 128).any()
    # the label strip has text over each of the three panels
    thirds = np.array_split(np.arange(frame.shape[1]), 3)
    for cols in thirds:
        assert (strip[:, cols[0] : cols[0] + 120] < 128).any()
    assert PANEL_LABELS == ("camera view", "binary image (Algorithm 2)", "top view")


def test_plot_trajectory_returns_a_figure_with_the_legend_outside_the_arena(run, tmp_path):
    world, result = run
    fig = plot_trajectory(world, result)
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    legend = ax.get_legend()
    assert legend is not None
    fig.canvas.draw()
    assert legend.get_window_extent().x0 >= ax.get_window_extent().x1  # right of the arena
    path = tmp_path / "t.png"
    assert isinstance(plot_trajectory(world, result, path), Figure) and path.stat().st_size > 1000


def test_step_log_writes_enums_by_name(run, tmp_path):
    _, result = run
    path = tmp_path / "steps.csv"
    rows = write_steps_csv(result, path)
    with open(path, newline="") as f:
        table = list(csv.DictReader(f))
    assert len(table) == rows == len(result.steps["t"])
    names = set(WheelAction.__members__)
    assert {r["action"] for r in table} <= names and "straight" in {r["action"] for r in table}
    assert all(r["look"].isdigit() and r["tracking"] in ("0", "1") for r in table)
    assert float(table[-1]["t"]) == result.steps["t"][-1]


def test_worst_worlds_plot_has_a_legend_and_the_scores(run, tmp_path):
    world, result = run
    fig = plot_worst([7, 9], [world, world], [result, result], tmp_path / "worst.png", 2)
    assert fig.legends and {"planned path", "travelled path"} <= {t.get_text() for t in fig.legends[0].texts}
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert len(titles) == 2 and all(f"score {result.score:.3f}" in t for t in titles)
    assert (tmp_path / "worst.png").stat().st_size > 1000


def _records():
    rng = np.random.default_rng(0)
    out = []
    for structure in ("", "-V"):
        for opt in ("DyHS", "PSO", "GA"):
            for name in (f"{opt}BA", f"{opt}-HASBA-Con", f"{opt}-HASBA-Pref"):
                evals = 2000 if "Pref" in name else 4000
                for _ in range(3):
                    curve = np.sort(rng.uniform(1, 10, 20))[::-1]
                    out.append(
                        {
                            "configuration": name + structure,
                            "history_best_x": curve,
                            "history_best_y": curve,
                            "history_evaluations": np.linspace(evals / 20, evals, 20),
                            "test_iae": float(rng.uniform(1, 2)),
                        }
                    )
    return out


def test_convergence_plot_has_a_panel_per_optimiser_and_states_budgets():
    records = _records()
    names = sorted({r["configuration"] for r in records})
    fig = plot_convergence(records, names)
    axes = [ax for ax in fig.axes if ax.lines]
    assert sorted(ax.get_title() for ax in axes) == ["DyHS", "GA", "PSO"]
    for ax in axes:
        styles = {(line.get_color(), line.get_linestyle()) for line in ax.lines}
        assert len(styles) == len(ax.lines) == 6  # 3 strategies x fixed/variable, all distinct
        labels = [t.get_text() for t in ax.get_legend().texts]
        assert any("HASBA-Pref: 2,000 evals" in lab for lab in labels)
        assert any("BA (V): 4,000 evals" in lab for lab in labels)


def test_box_plot_takes_a_log_axis_when_an_outlier_would_squash_it():
    records = _records()
    names = sorted({r["configuration"] for r in records})
    assert plot_boxes(records, names).axes[0].get_yscale() == "linear"
    records[0]["test_iae"] = 500.0
    records[1]["test_iae"] = math.inf
    fig = plot_boxes(records, names)
    assert fig.axes[0].get_yscale() == "log"
    assert any("1 diverged" in t.get_text() for t in fig.axes[0].texts)


def _subparsers(parser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            yield from action.choices.items()


def test_every_option_has_one_help_line_and_says_its_default_once():
    for name, sub in _subparsers(build_parser()):
        formatter = sub._get_formatter()
        for action in sub._actions:
            if isinstance(action, argparse._HelpAction):
                continue
            assert action.help and action.help.strip(), f"harmonav {name} {action.dest}: no help"
            text = formatter._expand_help(action) if action.help else ""
            assert text.lower().count("default:") <= 1 and "(default: )" not in text, (
                f"{name} {action.dest}: {text}"
            )
        page = sub.format_help()
        assert "(default: )" not in page and "(default: None)" not in page, name


def _bound_classes(module, seen=None):
    import inspect

    seen = set() if seen is None else seen
    for name in dir(module):
        obj = getattr(module, name)
        if inspect.ismodule(obj) and obj.__name__.startswith("harmonav._core") and id(obj) not in seen:
            seen.add(id(obj))
            yield from _bound_classes(obj, seen)
        elif (
            inspect.isclass(obj)
            and obj.__module__.startswith("harmonav")
            and not issubclass(obj, BaseException)
        ):
            yield obj


def test_every_bound_class_has_a_repr_of_its_own():
    import harmonav._core as core

    classes = list(_bound_classes(core))
    assert len(classes) > 50
    plain = [c.__qualname__ for c in classes if c.__repr__ is object.__repr__]
    assert not plain, plain


def test_logs_repr_their_fields_not_an_address(run):
    from harmonav import presets
    from harmonav.sim import Plant, Reference, SimulationOptions, simulate

    world, result = run
    look = result.looks_log[0]
    text = repr(look)
    assert text.startswith("LookRecord(") and "object at 0x" not in text
    assert f"t={look.t!r}" in text and "frame=array(shape=(240, 320, 3), dtype=uint8)" in text
    traces = simulate(
        presets.axis_controller(),
        Plant.integrator(),
        Reference.sine(amplitude=1.0, omega=0.1),
        SimulationOptions(t_final=20.0, dt=1.0, record=True),
    ).traces
    text = repr(traces)
    assert text.startswith("Traces(t=array(shape=(21,)") and "theta=array(shape=(21, 25)" in text
    navigator = nav.Navigator(world, nav.default_controllers(), nav.default_camera(), nav.default_config())
    assert repr(navigator).startswith("Navigator(world=World(name='simple'")


def test_step_log_is_built_once_and_read_only(run):
    _, result = run
    a, b = result.steps, result.steps
    assert a is not b and a["x"] is b["x"]  # the same columns, not copies
    with pytest.raises(ValueError, match="read-only"):
        a["x"][0] = 1.0
    a["extra"] = np.zeros(1)  # a caller's dict is its own
    assert "extra" not in result.steps


def _parameters(func) -> list[str]:
    """The parameter names of a bound function or method, from its signature line."""
    import inspect

    try:
        return [p for p in inspect.signature(func).parameters if p not in ("self", "args", "kwargs")]
    except (TypeError, ValueError):
        lines = func.__doc__.strip().splitlines()
        # an overloaded function: the first overload's signature, "1. name(...)"
        first = next((ln[3:] for ln in lines if ln.startswith("1. ")), lines[0])
        inner = first[first.index("(") + 1 : first.rindex(") ->") if ") ->" in first else first.rindex(")")]
        parts, depth, current = [], 0, ""
        for ch in inner:  # split at the commas outside brackets (defaults hold commas)
            depth += ch in "([{"
            depth -= ch in ")]}"
            if ch == "," and depth == 0:
                parts.append(current)
                current = ""
            else:
                current += ch
        parts.append(current)
        names = [part.split(":")[0].split("=")[0].strip() for part in parts]
        return [n for n in names if n and n not in ("self", "*", "/")]


def test_the_public_api_documents_every_parameter():
    from harmonav.control import AdaptiveFuzzyController
    from harmonav.design.protocol import design_pair
    from harmonav.fuzzy import TSSystem
    from harmonav.optim import DyHS, Optimizer
    from harmonav.sim import simulate
    from harmonav.vision import Pipeline

    for func in (
        simulate,
        nav.Navigator.__init__,
        nav.Navigator.run,
        Pipeline.__init__,
        Pipeline.run,
        AdaptiveFuzzyController.__init__,
        TSSystem.__init__,
        TSSystem.from_fis,
        Optimizer.minimize,
        DyHS.__init__,
        design_pair,
    ):
        doc = func.__doc__ or ""
        names = _parameters(func)
        if names:
            assert "Args:" in doc, func.__qualname__
            section = doc.split("Args:", 1)[1]
            for name in names:
                assert f"    {name}:" in section, (func.__qualname__, name)
        assert "Returns:" in doc or func.__name__ == "__init__" or "Raises:" in doc, func.__qualname__


def test_the_top_view_draws_every_obstacle_in_its_colour_within_the_axis_limits():
    from matplotlib.collections import PolyCollection

    from harmonav.nav.plots import draw_world

    world = nav.load_world(str(nav.barn_paths()[7]))
    fig = Figure()
    ax = fig.add_subplot()
    draw_world(ax, world)
    (obstacles,) = [c for c in ax.collections if isinstance(c, PolyCollection)]
    assert len(obstacles.get_paths()) == len(world.obstacles)
    first = world.obstacles[0]
    assert tuple(obstacles.get_facecolor()[0][:3]) == pytest.approx([c / 255 for c in reversed(first.colour)])
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    for o in world.obstacles:
        x, y = o.position_at(0.0)
        assert x0 <= x <= x1 and y0 <= y <= y1
