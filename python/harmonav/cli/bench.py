"""``harmonav bench barn`` and ``harmonav bench worlds``: the navigation loop on many worlds, in parallel.

``bench barn`` runs the 300 BARN scenes; ``bench worlds DIR`` runs every world file of a folder,
``bench worlds --count N --seed S [--family NAME ...]`` worlds generated on the spot
(:mod:`harmonav.nav.families`), and reports per family.
"""

from __future__ import annotations

import contextlib
import csv
import glob
import os
import threading
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor

from .. import ConfigError
from .._files import atomic_open, write_json_atomic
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
    from ..nav.families import DEFAULT_ROBOT_WIDTH, FAMILIES

    p = sub.add_parser(
        "bench",
        help="benchmarks: 'bench barn' runs the 300 BARN worlds, 'bench worlds' a folder or generated families",
        description="barn: run the navigation on all 300 BARN scenes (robot width 0.43 m, camera only) in "
        "parallel and report success, collision, no-path and timeout rates and the mean BARN score. "
        "worlds: the same for every world file in DIR, or for --count worlds generated with --seed from the "
        f"families ({', '.join(FAMILIES)}; every world checked passable for the footprint with 3 cm a side), "
        "reported per family, with the worst worlds' plots.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("suite", choices=["barn", "worlds"], help="which benchmark")
    p.add_argument(
        "dir", nargs="?", default="", help="worlds: a folder of world files (instead of generating)"
    )
    p.add_argument("--controllers", default="", help="controller pair file; default: presets")
    p.add_argument(
        "--jobs",
        type=_args.integer(1, 1024),
        default=os.cpu_count() or 1,
        help="worlds run at once (threads)",
    )
    p.add_argument("--worlds", default="", help="barn: subset, e.g. '0-49' or '3,17,250' (default: all 300)")
    p.add_argument(
        "--family",
        action="append",
        default=None,
        choices=FAMILIES,
        help="worlds: generate this family (repeat)",
    )
    p.add_argument(
        "--count",
        type=_args.integer(1, 100000),
        default=24,
        help="worlds: how many to generate, families in turn",
    )
    p.add_argument(
        "--seed", type=int, default=None, help="worlds: generator seed (default: a fresh one, printed)"
    )
    p.add_argument(
        "--robot-width",
        type=float,
        default=DEFAULT_ROBOT_WIDTH,
        help="worlds: robot width [m] (the worlds are generated passable for it)",
    )
    add_common_options(p)
    p.add_argument(
        "--out",
        default=None,
        help="output folder (results.csv, summary.json, worst.png; default: bench_barn or bench_worlds)",
    )
    p.add_argument(
        "--worst", type=_args.integer(0, 100000), default=6, help="worlds shown in the plot of the worst runs"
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
    if args.jobs < 1:
        raise ConfigError("--jobs", f"must be >= 1, got {args.jobs}")
    if args.suite == "barn":
        return run_barn(args)
    return run_worlds(args)


def _import_plotting() -> None:
    """Imports what plot_worst needs (matplotlib's figure and Agg, the run plots: about 1 s)."""
    import matplotlib.backends.backend_agg  # noqa: F401
    import matplotlib.figure  # noqa: F401

    from ..nav import plots  # noqa: F401


@contextlib.contextmanager
def serial_opencv(jobs: int):
    """OpenCV's own threads off while `jobs` (> 1) runs share the cores: the runs already keep
    every core busy, and OpenCV's thread pool on a 320 x 240 frame costs more than it gives."""
    from .. import vision

    if jobs <= 1:
        yield
        return
    before = vision.get_num_threads()
    vision.set_num_threads(0)
    try:
        yield
    finally:
        vision.set_num_threads(before)


def navigate_all(worlds, controllers, camera, cfg, jobs: int, plots: bool = False, load=None):
    """Every world navigated once, `jobs` at a time (the C++ loop releases the GIL); (worlds,
    results, wall [s]). With `plots`, what the plot of the worst runs needs is imported meanwhile,
    on one more thread. With `load`, `worlds` are what it loads a world from (a file name), each
    loaded in its job."""
    from ..nav import Navigator

    def one(item):
        world = load(item) if load else item
        return world, Navigator(world, controllers, camera, cfg).run()

    t0 = time.perf_counter()
    importer = threading.Thread(target=_import_plotting, daemon=True) if plots else None
    if importer is not None:
        importer.start()
    with serial_opencv(jobs), ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        done = list(pool.map(one, worlds))
    if importer is not None:
        importer.join()
    return [w for w, _ in done], [r for _, r in done], time.perf_counter() - t0


def result_row(name: str, r) -> dict:
    return {
        "name": name,
        "outcome": r.outcome.name,
        "success": int(r.success),
        "time_s": round(r.time, 3),
        "score": round(r.score, 5),
        "path_length_m": round(r.path_length, 3),
        "iae": round(r.iae, 5),
        "min_clearance_m": round(r.min_clearance, 4),
        "looks": r.looks,
        "turn_time_s": round(r.turn_time, 2),
        "guard_stops": r.guard_stops,
        "guard_fallbacks": r.guard_fallbacks,
        "collision_moving": int(r.collision_moving) if r.outcome.name == "collision" else "",
        "collision_in_view": int(r.collision_in_view) if r.outcome.name == "collision" else "",
        "message": r.message,
        "compute_s": round(r.compute_seconds, 4),
    }


def write_csv(path: str, rows: list[dict]) -> None:
    with atomic_open(path) as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)


def rates(results) -> dict:
    n = max(len(results), 1)
    counts = Counter(r.outcome.name for r in results)
    collisions = [r for r in results if r.outcome.name == "collision"]
    return {
        "worlds": len(results),
        "reached": counts["reached_goal"],
        "success_rate": counts["reached_goal"] / n,
        "collisions": len(collisions),
        "static_collisions": sum(not r.collision_moving for r in collisions),
        "moving_collisions": sum(r.collision_moving for r in collisions),
        "moving_collisions_driven_in_view": sum(
            r.collision_moving and r.collision_in_view and r.collision_robot_speed > 0.02 for r in collisions
        ),
        "collision_rate": counts["collision"] / n,
        "no_path_rate": counts["no_path"] / n,
        "timeout_rate": counts["timeout"] / n,
        "error_rate": counts["error"] / n,
        "mean_score": sum(r.score for r in results) / n,
        "mean_turn_time_s": sum(r.turn_time for r in results) / n,
    }


def run_barn(args) -> int:
    from ..nav import BARN_ROBOT_WIDTH, barn_paths, load_world

    paths = barn_paths()
    indices = parse_subset(args.worlds, len(paths))
    controllers = load_controllers(args.controllers)
    camera = load_camera_option(args.camera)
    cfg = make_config(args, BARN_ROBOT_WIDTH, controllers)
    note = pair_settings_note(args, controllers)
    if note:
        print(note)
    out = args.out or "bench_barn"
    worlds, results, wall = navigate_all(
        [str(paths[i]) for i in indices],
        controllers,
        camera,
        cfg,
        args.jobs,
        plots=args.worst > 0,
        load=load_world,
    )
    os.makedirs(out, exist_ok=True)
    rows = [{"world": i, **result_row(w.name, r)} for i, w, r in zip(indices, worlds, results, strict=True)]
    write_csv(os.path.join(out, "results.csv"), rows)
    sim_time = sum(r.time for r in results)
    summary = {
        **rates(results),
        "robot_width_m": BARN_ROBOT_WIDTH,
        "robot": robot_option(args, controllers).name,
        "v_ref_m_per_s": min(r.reference_speed for r in results),
        "dt_s": cfg.loop.dt,
        "settings": note or "defaults and options",
        "planner": args.planner,
        "feedback": args.feedback,
        "wall_s": wall,
        "jobs": args.jobs,
        "simulated_s": sim_time,
        "real_time_factor_per_job": sim_time / max(sum(r.compute_seconds for r in results), 1e-9),
    }
    write_json_atomic(os.path.join(out, "summary.json"), summary)
    if args.worst > 0:
        plot_worst(indices, worlds, results, os.path.join(out, "worst.png"), args.worst)
    n = len(results)
    print(
        f"BARN: {n} worlds, success {100 * summary['success_rate']:.1f} %, collision "
        f"{100 * summary['collision_rate']:.1f} %, no path {100 * summary['no_path_rate']:.1f} %, timeout "
        f"{100 * summary['timeout_rate']:.1f} %, mean score {summary['mean_score']:.4f} "
        f"(robot '{summary['robot']}', v_ref = {summary['v_ref_m_per_s']:.2f} m/s, dt = {cfg.loop.dt:g} s), "
        f"{wall:.1f} s wall on "
        f"{args.jobs} threads"
    )
    print(f"wrote results.csv, summary.json{', worst.png' if args.worst > 0 else ''} to {out}/")
    return 0


def load_folder(folder: str):
    from ..nav import load_world

    files = sorted(glob.glob(os.path.join(folder, "*.json")))
    if not files:
        raise ConfigError("dir", f"no world files (*.json) in '{folder}'")
    return [load_world(f) for f in files]


def run_worlds(args) -> int:
    from ..nav.families import FAMILIES, generate_worlds, world_family

    out = args.out or "bench_worlds"
    t0 = time.perf_counter()
    # The options first: a bad file must not wait for hundreds of worlds to be generated.
    controllers = load_controllers(args.controllers)
    camera = load_camera_option(args.camera)
    cfg = make_config(args, args.robot_width, controllers)
    if args.dir:
        if args.family or args.seed is not None:
            raise ConfigError("dir", "give either a folder of worlds or --family / --seed to generate them")
        worlds = load_folder(args.dir)
        origin = f"{len(worlds)} worlds from {args.dir}"
    else:
        seed = args.seed if args.seed is not None else int.from_bytes(os.urandom(4), "little") % 1_000_000
        families = args.family or list(FAMILIES)
        made = generate_worlds(
            args.count,
            seed,
            families,
            folder=os.path.join(out, "worlds"),
            robot_width=args.robot_width,
            jobs=args.jobs,
        )
        worlds = [fw.world for fw in made]
        origin = f"{len(worlds)} worlds generated with seed {seed} ({', '.join(families)}; in {out}/worlds)"
    note = pair_settings_note(args, controllers)
    print(
        f"bench worlds: {origin}; robot width {args.robot_width:g} m, "
        f"{'pair ' + args.controllers if args.controllers else 'preset pair'}, dt {cfg.loop.dt:g} s"
        + (f"; {note}" if note else "")
    )
    worlds, results, wall = navigate_all(worlds, controllers, camera, cfg, args.jobs, plots=args.worst > 0)
    os.makedirs(out, exist_ok=True)
    fams = [world_family(w) for w in worlds]
    rows = [{"family": f, **result_row(w.name, r)} for f, w, r in zip(fams, worlds, results, strict=True)]
    write_csv(os.path.join(out, "results.csv"), rows)
    order = [f for f in FAMILIES if f in fams] + sorted({f for f in fams if f not in FAMILIES})
    per_family = {f: rates([r for g, r in zip(fams, results, strict=True) if g == f]) for f in order}
    total = rates(results)
    summary = {
        "origin": origin,
        "robot_width_m": args.robot_width,
        "dt_s": cfg.loop.dt,
        "settings": note or "defaults and options",
        "families": per_family,
        "all": total,
        "wall_s": wall,
        "jobs": args.jobs,
    }
    write_json_atomic(os.path.join(out, "summary.json"), summary)
    if args.worst > 0:
        plot_worst([w.name for w in worlds], worlds, results, os.path.join(out, "worst.png"), args.worst)
    print(f"{'family':<11} {'worlds':>6} {'reached':>8} {'collision':>9} {'no path':>7} {'timeout':>7} "
          f"{'score':>6} {'turning':>8}")  # fmt: skip
    for f in order + ["all"]:
        s = per_family.get(f, total)
        print(
            f"{f:<11} {s['worlds']:>6} {s['reached']:>8} {s['collisions']:>9} "
            f"{round(s['no_path_rate'] * s['worlds']):>7} {round(s['timeout_rate'] * s['worlds']):>7} "
            f"{s['mean_score']:>6.3f} {s['mean_turn_time_s']:>7.1f}s"
        )
    n = len(results)
    print(
        f"all: {total['reached']}/{n} reached ({100 * total['success_rate']:.1f} %), collisions "
        f"{total['collisions']} (static {total['static_collisions']}, moving {total['moving_collisions']}, "
        f"driven into a mover in view {total['moving_collisions_driven_in_view']})"
    )
    missed = [f"{w.name} ({r.outcome.name})" for w, r in zip(worlds, results, strict=True) if not r.success]
    print(
        "not reached: " + (", ".join(missed[:8]) + (" ..." if len(missed) > 8 else "") if missed else "none")
    )
    print(
        f"wrote results.csv, summary.json{', worst.png' if args.worst > 0 else ''} to {out}/ "
        f"in {time.perf_counter() - t0:.1f} s ({wall:.1f} s navigating on {args.jobs} threads)"
    )
    return 0


def _label(label) -> str:
    return f"barn_{label:03d}" if isinstance(label, int) else str(label)


def plot_worst(labels, worlds, results, path, count):
    """The worst runs (collisions first, then the lowest BARN score), each titled with its label (a BARN
    index or a world's name), outcome, score and clearance, under one legend."""
    from matplotlib.figure import Figure

    from .._files import atomic_path
    from ..nav.plots import _plot_run

    order = sorted(
        range(len(results)),
        key=lambda k: (results[k].outcome.name != "collision", results[k].score, -results[k].min_clearance),
    )[:count]
    cols = min(3, len(order))
    rows = (len(order) + cols - 1) // cols
    width, height = 4.0 * cols, 5.5 * rows + 0.6
    fig = Figure(figsize=(width, height))
    # Fixed margins [in] (the constrained layout engine took a third of a 300-world run's tail):
    # the y labels on the left, two title lines over each panel, the legend below and the title above.
    axes = fig.subplots(rows, cols, squeeze=False)
    fig.subplots_adjust(
        left=0.75 / width,
        right=1.0 - 0.15 / width,
        bottom=1.0 / height,
        top=1.0 - 0.95 / height,
        wspace=0.2,
        hspace=1.25 / 5.5,
    )
    for ax in axes.ravel()[len(order) :]:
        ax.axis("off")
    for ax, k in zip(axes.ravel(), order, strict=False):
        r = results[k]
        title = (
            f"{_label(labels[k])}: {r.outcome.name}\nscore {r.score:.3f}, "
            f"min clearance {r.min_clearance:.2f} m, {r.time:.0f} s"
        )
        _plot_run(ax, worlds[k], r, title=title, legend=False)
        ax.title.set_fontsize(9)
    handles: dict = {}
    for ax in axes.ravel()[: len(order)]:
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(lab, h)
    names = list(handles)
    fig.legend(
        [handles[lab] for lab in names],
        names,
        loc="lower center",
        bbox_to_anchor=(0.5, 0.1 / height),
        ncol=len(labels),
        fontsize=9,
    )
    fig.suptitle(f"the {len(order)} lowest scores (score = success * t_opt / clip(t, 2 t_opt, 8 t_opt))")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=100)
    return fig
