"""``harmonav figures``: the six-panel comparison of Figs. 3 and 4."""

from __future__ import annotations

import os
import re

from .._files import write_json_atomic
from . import _args
from ._help import HelpFormatter
from .navigate import add_common_options, load_camera_option, make_config, pair_settings_note

#: The six panels of Figs. 3-4: (label, file stems accepted, MF counts of Table 1 for the preset stand-in).
PANELS = [
    ("(a) fixed DyHSBA", ("dyhsba", "ba", "dyhs_ba_fixed"), (5, 5)),
    ("(b) fixed DyHS-HASBA-Con", ("dyhs_hasba_con", "hasba_con", "con", "dyhs_con_fixed"), (5, 5)),
    ("(c) fixed DyHS-HASBA-Pref", ("dyhs_hasba_pref", "hasba_pref", "pref", "dyhs_pref_fixed"), (5, 5)),
    ("(d) variable DyHSBA", ("dyhsba_v", "ba_v", "dyhs_ba_variable"), (3, 5)),
    (
        "(e) variable DyHS-HASBA-Con",
        ("dyhs_hasba_con_v", "hasba_con_v", "con_v", "dyhs_con_variable"),
        (4, 4),
    ),
    (
        "(f) variable DyHS-HASBA-Pref",
        ("dyhs_hasba_pref_v", "hasba_pref_v", "pref_v", "dyhs_pref_variable"),
        (4, 6),
    ),
]
#: The configuration names of the shipped designed pairs (harmonav.design), per panel.
SHIPPED = ["DyHSBA", "DyHS-HASBA-Con", "DyHS-HASBA-Pref", "DyHSBA-V", "DyHS-HASBA-Con-V", "DyHS-HASBA-Pref-V"]


def add_parser(sub) -> None:
    p = sub.add_parser(
        "figures",
        help="the six-panel navigation comparison of Figs. 3-4",
        description="Navigate one world with the six controller pairs of Figs. 3-4 (fixed and variable structure x "
        "DyHSBA, HASBA-Con, HASBA-Pref) and draw the six top views side by side. Pairs come from --controllers-dir "
        "(files named after the configuration, e.g. dyhs_hasba_pref_v.json or dyhs-pref-variable.json), else from "
        "the designed pairs shipped with harmonav; a missing one is replaced by a preset pair with the MF counts of "
        "Table 1, marked 'preset' in its panel.",
        formatter_class=HelpFormatter,
    )
    p.add_argument(
        "--world",
        default="environment_1",
        help="world file or example name (environment_1: Fig. 3, environment_2: Fig. 4)",
    )
    p.add_argument("--controllers-dir", default="", help="folder with the designed controller pair files")
    p.add_argument("--robot-width", type=_args.positive, default=0.3, help="[m]")
    add_common_options(p)
    p.set_defaults(planner="image")
    p.add_argument("--out", default="figure.png", help="the six-panel figure")
    p.set_defaults(run=run)


def _normalise(stem: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", stem.lower()).strip("_")


def find_pairs(folder: str) -> dict[int, str]:
    """Panel index -> controller pair file, from the file names in `folder`."""
    found: dict[int, str] = {}
    if not folder:
        return found
    files = {
        _normalise(os.path.splitext(f)[0]): os.path.join(folder, f)
        for f in sorted(os.listdir(folder))
        if f.endswith(".json")
    }
    for k, (_, stems, _) in enumerate(PANELS):
        for stem in stems:
            for name, path in files.items():
                if name == stem or name.endswith("_" + stem):
                    found.setdefault(k, path)
    return found


def _shipped(name: str):
    """The shipped designed pair of a configuration, or None."""
    try:
        from ..design import shipped_controllers

        return shipped_controllers(name)
    except (ImportError, ValueError):
        return None


def run(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..control import ControllerPair
    from ..nav import Navigator, example_world
    from ..nav.plots import _plot_run
    from ..presets import axis_controller

    world = example_world(args.world)
    camera = load_camera_option(args.camera)
    pairs = find_pairs(args.controllers_dir)
    fig, axes = plt.subplots(2, 3, figsize=(13, 9))
    summary = []
    last_note = ""
    for k, (label, _, (mx, my)) in enumerate(PANELS):
        shipped = None if args.controllers_dir else _shipped(SHIPPED[k])
        if k in pairs:
            pair, origin = ControllerPair.load(pairs[k]), os.path.basename(pairs[k])
        elif shipped is not None:
            pair, origin = shipped, f"shipped {SHIPPED[k]}"
        else:
            pair = ControllerPair(
                x=axis_controller(mf_count=mx, adaptation_gain=0.01, name="x"),
                y=axis_controller(mf_count=my, adaptation_gain=0.1, name="y"),
            )
            origin = f"preset {mx}/{my} MFs"
        cfg = make_config(args, args.robot_width, pair)  # dt and v_ref: the pair's own unless given
        note = pair_settings_note(args, pair)
        r = Navigator(world, pair, camera, cfg).run()
        ax = axes.ravel()[k]
        _plot_run(
            ax,
            world,
            r,
            title=f"{label}\n{'shipped pair' if origin.startswith('shipped') else origin}: "
            f"{r.outcome.name}, IAE {r.iae:.3f}\ndt {cfg.loop.dt:g} s, v_ref {r.reference_speed:.2f} m/s",
            legend=False,
        )
        summary.append(
            {
                "panel": label,
                "controllers": origin,
                "outcome": r.outcome.name,
                "iae": r.iae,
                "time_s": r.time,
                "dt_s": cfg.loop.dt,
                "v_ref_m_per_s": r.reference_speed,
                "settings": note or "defaults and options",
            }
        )
        print(
            f"{label:32s} {origin:28s} {r.outcome.name:13s} IAE {r.iae:.4f}  t {r.time:.1f} s  "
            f"(dt {cfg.loop.dt:g} s, v_ref {r.reference_speed:.2f} m/s)"
        )
        if note and note != last_note:
            print(f"{'':33s}{note}")
        last_note = note
    fig.suptitle(f"{world.name}: trajectories with the six controller pairs (as Figs. 3-4)")
    handles, labels = axes.ravel()[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize="small", frameon=False)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    figure = args.out if os.path.splitext(args.out)[1] else args.out + ".png"
    table = os.path.splitext(figure)[0] + ".json"
    fig.savefig(figure, dpi=110)
    plt.close(fig)
    write_json_atomic(table, summary)
    print(f"wrote {figure} and {table}")
    return 0
