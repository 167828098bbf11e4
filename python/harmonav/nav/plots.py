"""Pictures of navigation runs: the top view of Figs. 3-4, animation frames, step logs."""

from __future__ import annotations

import csv
import math
import os

import numpy as np

from .._core.nav import NavResult, Shape, World
from .._files import atomic_open, atomic_path

__all__ = [
    "PANEL_LABELS",
    "animation_frames",
    "draw_world",
    "frame_delays",
    "plot_trajectory",
    "write_animation",
    "write_steps_csv",
]


def draw_world(ax, world: World, t: float = 0.0) -> None:
    """Obstacles (at time t), start and goal on a matplotlib axis (world frame, metres)."""
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Circle

    # One collection of outlines for all obstacles, made with numpy: a BARN scene has a few hundred,
    # and a patch object each took most of the time of `bench barn`'s plot. A cylinder is a
    # 64-gon (within 0.12 % of its radius).
    shapes, colours = [], []
    ring = np.exp(1j * np.linspace(0.0, 2.0 * np.pi, 64, endpoint=False))
    ring = np.stack([ring.real, ring.imag], axis=1)
    for o in world.obstacles:
        x, y = o.position_at(t)
        colours.append(tuple(c / 255 for c in reversed(o.colour)))
        if o.shape == Shape.cylinder:
            shapes.append((x, y) + o.radius * ring)
        else:
            c, s = math.cos(o.yaw), math.sin(o.yaw)
            hx, hy = o.size[0] / 2, o.size[1] / 2
            corners = np.array([(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)])
            shapes.append((x, y) + corners @ np.array([[c, s], [-s, c]]))
    if shapes:
        # (add_collection updates the axis' data limits from the vertices itself)
        ax.add_collection(
            PolyCollection(shapes, closed=True, facecolors=colours, edgecolors="none", linewidths=0)
        )
    ax.plot(world.start.x, world.start.y, "o", color="tab:green", ms=7, label="start")
    ax.plot(*world.goal, "*", color="tab:orange", ms=12, label="goal")
    ax.add_patch(Circle(tuple(world.goal), world.goal_tolerance, fill=False, ls=":", color="tab:orange"))


def _draw_movers(ax, world: World, until: float) -> None:
    """Each moving obstacle along its track over the run: its centre's path and its outline, fading
    from the start to where it stands at the end."""
    from matplotlib.patches import Circle

    movers = [o for o in world.obstacles if o.motion.kind.name != "none" and o.motion.speed > 0]
    if not movers or until <= 0:
        return
    ts = np.linspace(0.0, until, max(2, int(until / 0.5) + 1))
    for o in movers:
        colour = tuple(c / 255 for c in reversed(o.colour))
        track = np.array([o.position_at(float(t)) for t in ts])
        ax.plot(track[:, 0], track[:, 1], ":", color=colour, lw=1.0)
        r = o.radius if o.shape == Shape.cylinder else 0.5 * min(o.size)
        for k, t in enumerate(ts[:: max(1, len(ts) // 6)]):
            x, y = o.position_at(float(t))
            ax.add_patch(Circle((x, y), r, fill=False, color=colour, lw=0.6, alpha=0.25 + 0.5 * k / 6))
        x, y = o.position_at(until)
        ax.add_patch(Circle((x, y), r, fill=False, color=colour, lw=1.4))


def _plot_run(ax, world: World, result: NavResult, title: str | None = None, legend: bool = True) -> None:
    from matplotlib.collections import LineCollection

    draw_world(ax, world)
    # Every look's planned path and its tracked part, as two collections (a line each was most of
    # the time of a plot of runs with a hundred looks).
    planned, tracked = [], []
    for look in result.looks_log:
        path = look.path
        if look.action != "track" or len(path) < 2:
            continue
        planned.append(np.asarray(path[:, :2]))
        seg = np.cumsum(np.r_[0.0, np.hypot(*np.diff(path, axis=0).T)])
        keep = seg <= look.tracked_length + 1e-9
        tracked.append(np.asarray(path[keep, :2]))
    if planned:
        ax.add_collection(
            LineCollection(planned, colors="tab:blue", linewidths=0.6, alpha=0.45, label="planned path")
        )
        ax.add_collection(LineCollection(tracked, colors="tab:blue", linewidths=1.6, label="tracked part"))
    steps = result.steps
    if len(steps["x"]):
        ax.plot(steps["x"], steps["y"], "-", color="tab:red", lw=1.2, label="travelled path")
    _draw_movers(ax, world, float(steps["t"][-1]) if len(steps["t"]) else 0.0)
    if result.outcome.name == "collision":
        cx, cy = result.collision_point
        ax.plot(cx, cy, "x", color="red", ms=11, mew=2.5, label="collision")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title or f"{world.name}: {result.outcome.name}, IAE {result.iae:.3f}")
    if legend:
        # beside the arena, never over it
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8)


def plot_trajectory(
    world: World,
    result: NavResult,
    path: str | os.PathLike | None = None,
    title: str | None = None,
    *,
    dpi: int = 120,
):
    """The top view (obstacles, each planned path, the travelled path) as in Figs. 3 and 4.

    Returns the matplotlib Figure (like the other plot functions); with ``path`` it is
    also written there (atomically). The legend stands to the right of the arena.
    """
    from matplotlib.figure import Figure

    b = world.bounds()
    aspect = (b[3] - b[1] + 1) / max(b[2] - b[0] + 1, 1e-3)
    fig = Figure(figsize=(8, min(10, max(4, 6 * aspect))), layout="constrained")
    ax = fig.add_subplot(1, 1, 1)
    _plot_run(ax, world, result, title)
    if path is not None:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=dpi)
    return fig


def _top_view(world: World, result: NavResult, upto: float, size: int, planned=None) -> np.ndarray:
    import cv2

    b = world.bounds()
    xs = [b[0], b[2]]
    ys = [b[1], b[3]]
    steps = result.steps
    if len(steps["x"]):
        xs += [float(np.min(steps["x"])), float(np.max(steps["x"]))]
        ys += [float(np.min(steps["y"])), float(np.max(steps["y"]))]
    x0, x1, y0, y1 = min(xs) - 0.5, max(xs) + 0.5, min(ys) - 0.5, max(ys) + 0.5
    scale = size / max(x1 - x0, y1 - y0)
    img = np.full((size, size, 3), 245, np.uint8)

    def px(x, y):
        return int(round((x - x0) * scale)), int(round(size - 1 - (y - y0) * scale))

    for o in world.obstacles:
        x, y = o.position_at(upto)
        colour = tuple(int(c) for c in o.colour)
        if o.shape == Shape.cylinder:
            cv2.circle(img, px(x, y), max(1, int(round(o.radius * scale))), colour, -1, cv2.LINE_AA)
        else:
            c, s = math.cos(o.yaw), math.sin(o.yaw)
            hx, hy = o.size[0] / 2, o.size[1] / 2
            pts = np.array(
                [
                    px(x + c * a - s * bb, y + s * a + c * bb)
                    for a, bb in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))
                ]
            )
            cv2.fillConvexPoly(img, pts.astype(np.int32), colour, cv2.LINE_AA)
    cv2.drawMarker(img, px(*world.goal), (0, 140, 255), cv2.MARKER_STAR, 12, 2)
    if planned is not None and len(planned) >= 2:
        cv2.polylines(
            img, [np.array([px(x, y) for x, y in planned], np.int32)], False, (200, 120, 30), 1, cv2.LINE_AA
        )
    keep = steps["t"] <= upto
    if np.count_nonzero(keep) >= 2:
        pts = np.array([px(x, y) for x, y in zip(steps["x"][keep], steps["y"][keep], strict=True)], np.int32)
        cv2.polylines(img, [pts], False, (30, 30, 220), 2, cv2.LINE_AA)
        cv2.circle(img, tuple(int(v) for v in pts[-1]), 3, (30, 30, 220), -1)
    return img


#: Labels of the animation's three panels, left to right.
PANEL_LABELS = ("camera view", "binary image (Algorithm 2)", "top view")


def _label_strip(width: int, text: str, height: int = 20) -> np.ndarray:
    import cv2

    strip = np.full((height, width, 3), 255, np.uint8)
    cv2.putText(strip, text, (6, height - 6), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    return strip


def animation_frames(
    world: World, result: NavResult, *, camera=None, height: int = 240, speedup: float = 1.0
):
    """One image per recorded look (RGB): the camera view (with the planned pixels), the
    binary image and the top view, each panel labelled, with the run's time and action
    and the animation's speed-up above them."""
    import cv2

    for look in result.looks_log:
        frame, binary = look.frame, look.binary
        if frame is None or binary is None:
            continue
        view = frame.copy()
        bin_bgr = cv2.cvtColor(binary, cv2.COLOR_GRAY2BGR)
        pixels = look.pixels
        if len(pixels):
            for u, v in pixels.astype(int):
                cv2.circle(view, (u, v), 1, (255, 200, 0), -1)
                cv2.circle(bin_bgr, (u, v), 1, (255, 120, 0), -1)
        scale = height / frame.shape[0]
        view = cv2.resize(view, (int(frame.shape[1] * scale), height))
        bin_bgr = cv2.resize(bin_bgr, (int(frame.shape[1] * scale), height), interpolation=cv2.INTER_NEAREST)
        top = _top_view(world, result, look.t, height, look.path if len(look.path) else None)
        panels = [
            np.vstack([_label_strip(p.shape[1], label), p])
            for p, label in zip((view, bin_bgr, top), PANEL_LABELS, strict=True)
        ]
        separator = np.full((height + 20, 2, 3), 255, np.uint8)
        body = np.hstack([panels[0], separator, panels[1], separator, panels[2]])
        pace = "real time" if speedup == 1 else f"{speedup:g}x real time"
        header = _label_strip(body.shape[1], f"t = {look.t:5.1f} s   {look.action}   ({pace})", height=22)
        yield np.vstack([header, body])[:, :, ::-1]  # RGB


def frame_delays(result: NavResult, *, speedup: float = 1.0) -> list[float]:
    """How long each animation frame stands [s]: from its look to the next recorded look
    (the last one to the end of the run), divided by ``speedup``."""
    if not (speedup > 0 and math.isfinite(speedup)):
        raise ValueError(f"speedup: must be > 0, got {speedup}")
    times = [look.t for look in result.looks_log if look.frame is not None and look.binary is not None]
    ends = times[1:] + [max(result.time, times[-1] if times else 0.0)]
    return [max(end - t, 0.0) / speedup for t, end in zip(times, ends, strict=True)]


#: Shortest frame delay of a GIF that viewers respect [s] (browsers stretch shorter ones to 0.1 s).
GIF_MIN_DELAY = 0.02


def write_animation(
    world: World, result: NavResult, path: str | os.PathLike, *, speedup: float = 4.0, fps: float = 10.0
) -> int:
    """An animated GIF (``.gif``) or a video (``.mp4``/``.avi``) of the recorded looks, each
    frame standing as long as the run took to the next look divided by ``speedup`` (the
    speed-up is written on every frame). A video runs at ``fps`` frames per second, each
    look repeated to keep its duration. Returns the number of looks shown."""
    delays = frame_delays(result, speedup=speedup)
    frames = list(animation_frames(world, result, speedup=speedup))
    if not frames:
        return 0
    path = os.fspath(path)
    suffix = os.path.splitext(path)[1].lower()
    with atomic_path(path) as tmp:
        if suffix == ".gif":
            from PIL import Image

            # GIF delays count in hundredths of a second: round the running total so that the
            # rounding errors do not add up over a long run
            ends = np.round(np.cumsum(delays) * 100.0)
            centis = np.diff(np.r_[0.0, ends]).astype(int)
            durations = [max(int(c) * 10, int(GIF_MIN_DELAY * 1000)) for c in centis]
            images = [Image.fromarray(f) for f in frames]
            images[0].save(
                tmp, save_all=True, append_images=images[1:], duration=durations, loop=0, optimize=False
            )
        else:
            import cv2

            h, w = frames[0].shape[:2]
            fourcc = cv2.VideoWriter_fourcc(*("mp4v" if suffix == ".mp4" else "MJPG"))
            writer = cv2.VideoWriter(tmp, fourcc, fps, (w, h))
            if not writer.isOpened():
                raise OSError(f"cannot write video {path}")
            shown = 0
            ends = np.cumsum(delays)
            for f, end in zip(frames, ends, strict=True):
                count = max(1, int(round(end * fps)) - shown)
                for _ in range(count):
                    writer.write(np.ascontiguousarray(f[:, :, ::-1]))
                shown += count
            writer.release()
    return len(frames)


#: Step-log columns holding whole numbers, and the enumeration of the `action` column.
_INTEGER_COLUMNS = ("look", "tracking")


def write_steps_csv(result: NavResult, path: str | os.PathLike) -> int:
    """Every sampling step as CSV (atomically); returns the row count. Algorithm 3's
    ``action`` is written by name (``straight``, ``turn_left``, ...), ``look`` and
    ``tracking`` as integers, the other columns as exact decimal floats."""
    from ..robot import WheelAction

    steps = result.steps
    names = list(steps.keys())
    rows = len(steps["t"])
    action_names = {int(v): k for k, v in WheelAction.__members__.items()}

    def formatter(name):
        if name == "action":
            return lambda v: action_names[int(v)]
        if name in _INTEGER_COLUMNS:
            return lambda v: str(int(v))
        return lambda v: repr(float(v))

    formats = [formatter(n) for n in names]
    with atomic_open(path) as f:
        w = csv.writer(f)
        w.writerow(names)
        cols = [steps[n] for n in names]
        for i in range(rows):
            w.writerow([fmt(c[i]) for fmt, c in zip(formats, cols, strict=True)])
    return rows
