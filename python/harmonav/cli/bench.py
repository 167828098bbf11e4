"""``harmonav bench barn``: the navigation loop on the 300 BARN scenes, in parallel."""

from __future__ import annotations

import csv
import os
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor

from .. import ConfigError
from .._files import write_json_atomic
from . import _args
from ._help import HelpFormatter
from .navigate import (
    add_common_options,
    load_camera_option,
    load_controllers,
    make_config,
    pair_settings_note,
    robot_option,
)


def add_parser(sub) -> None:
    p = sub.add_parser(
        "bench",
        help="benchmarks: 'bench barn' runs the 300 BARN worlds",
        description="Run the navigation on all 300 BARN scenes (robot width 0.43 m, camera only) in parallel and "
        "report success, collision, no-path and timeout rates and the mean BARN score.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("suite", choices=["barn"], help="which benchmark")
    p.add_argument("--controllers", default="", help="controller pair file; default: presets")
    p.add_argument(
        "--jobs",
        type=_args.integer(1, 1024),
        default=os.cpu_count() or 1,
        help="worlds run at once (threads)",
    )
    p.add_argument("--worlds", default="", help="subset, e.g. '0-49' or '3,17,250' (default: all 300)")
    add_common_options(p)
    p.add_argument("--out", default="bench_barn", help="output folder (results.csv, summary.json, worst.png)")
    p.add_argument(
        "--worst", type=_args.integer(0, 300), default=6, help="worlds shown in the plot of the worst runs"
    )
    p.set_defaults(run=run)


def parse_subset(text: str, n: int) -> list[int]:
    """World indices from '0-49' or '3,17,250' (each in 0 ... n - 1); ConfigError("worlds") otherwise."""
    if not text:
        return list(range(n))

    def index(part: str) -> int:
        try:
            i = int(part, 10)
        except ValueError:
            raise ConfigError(
                "worlds", f"expected a world index or a range like 0-49, got '{part}'"
            ) from None
        if not 0 <= i < n:
            raise ConfigError("worlds", f"world {i} does not exist (there are {n}: 0 ... {n - 1})")
        return i

    out: list[int] = []
    for part in text.split(","):
        part = part.strip()
        a, dash, b = part.partition("-")
        if dash and a:  # a range a-b ('-3' is the index -3, refused)
            lo, hi = index(a), index(b)
            if lo > hi:
                raise ConfigError("worlds", f"the range {part} runs backwards (write {hi}-{lo})")
            out += range(lo, hi + 1)
        else:
            out.append(index(part))
    return out


def run(args) -> int:
    from ..nav import BARN_ROBOT_WIDTH, Navigator, barn_paths, load_world

    paths = barn_paths()
    indices = parse_subset(args.worlds, len(paths))
    controllers = load_controllers(args.controllers)
    camera = load_camera_option(args.camera)
    cfg = make_config(args, BARN_ROBOT_WIDTH, controllers)
    note = pair_settings_note(args, controllers)
    if note:
        print(note)
    worlds = [load_world(str(paths[i])) for i in indices]

    def one(world):
        return Navigator(world, controllers, camera, cfg).run()

    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(one, worlds))
    wall = time.perf_counter() - t0
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for i, w, r in zip(indices, worlds, results, strict=True):
        rows.append(
            {
                "world": i,
                "name": w.name,
                "outcome": r.outcome.name,
                "success": int(r.success),
                "time_s": round(r.time, 3),
                "score": round(r.score, 5),
                "path_length_m": round(r.path_length, 3),
                "iae": round(r.iae, 5),
                "min_clearance_m": round(r.min_clearance, 4),
                "looks": r.looks,
                "compute_s": round(r.compute_seconds, 4),
            }
        )
    with open(os.path.join(args.out, "results.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    n = len(results)
    counts = Counter(r.outcome.name for r in results)
    sim_time = sum(r.time for r in results)
    summary = {
        "worlds": n,
        "robot_width_m": BARN_ROBOT_WIDTH,
        "robot": robot_option(args, controllers).name,
        "v_ref_m_per_s": min(r.reference_speed for r in results),
        "dt_s": cfg.loop.dt,
        "settings": note or "defaults and options",
        "planner": args.planner,
        "feedback": args.feedback,
        "success_rate": counts["reached_goal"] / n,
        "collision_rate": counts["collision"] / n,
        "no_path_rate": counts["no_path"] / n,
        "timeout_rate": counts["timeout"] / n,
        "error_rate": counts["error"] / n,
        "mean_score": sum(r.score for r in results) / n,
        "wall_s": wall,
        "jobs": args.jobs,
        "simulated_s": sim_time,
        "real_time_factor_per_job": sim_time / max(sum(r.compute_seconds for r in results), 1e-9),
    }
    write_json_atomic(os.path.join(args.out, "summary.json"), summary)
    if args.worst > 0:
        plot_worst(indices, worlds, results, os.path.join(args.out, "worst.png"), args.worst)
    print(
        f"BARN: {n} worlds, success {100 * summary['success_rate']:.1f} %, collision "
        f"{100 * summary['collision_rate']:.1f} %, no path {100 * summary['no_path_rate']:.1f} %, timeout "
        f"{100 * summary['timeout_rate']:.1f} %, mean score {summary['mean_score']:.4f} "
        f"(robot '{summary['robot']}', v_ref = {summary['v_ref_m_per_s']:.2f} m/s, dt = {cfg.loop.dt:g} s), "
        f"{wall:.1f} s wall on "
        f"{args.jobs} threads"
    )
    print(f"wrote results.csv, summary.json{', worst.png' if args.worst > 0 else ''} to {args.out}/")
    return 0


def plot_worst(indices, worlds, results, path, count):
    """The worst runs (lowest BARN score first), each titled with its outcome, score and
    clearance, under one legend."""
    from matplotlib.figure import Figure

    from .._files import atomic_path
    from ..nav.plots import _plot_run

    order = sorted(range(len(results)), key=lambda k: (results[k].score, -results[k].min_clearance))[:count]
    cols = min(3, len(order))
    rows = (len(order) + cols - 1) // cols
    fig = Figure(figsize=(4 * cols, 5.5 * rows + 0.6), layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False)
    for ax in axes.ravel()[len(order) :]:
        ax.axis("off")
    for ax, k in zip(axes.ravel(), order, strict=False):
        r = results[k]
        title = (
            f"barn_{indices[k]:03d}: {r.outcome.name}\nscore {r.score:.3f}, "
            f"min clearance {r.min_clearance:.2f} m, {r.time:.0f} s"
        )
        _plot_run(ax, worlds[k], r, title=title, legend=False)
        ax.title.set_fontsize(9)
    handles, labels = {}, {}
    for ax in axes.ravel()[: len(order)]:
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(lab, h)
    labels = list(handles)
    fig.legend(
        [handles[lab] for lab in labels], labels, loc="outside lower center", ncol=len(labels), fontsize=9
    )
    fig.suptitle(f"the {len(order)} lowest BARN scores (score = success * t_opt / clip(t, 2 t_opt, 8 t_opt))")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=100)
    return fig
