"""``harmonav simulate``: one candidate controller simulation (Algorithm 1)."""

from __future__ import annotations

import numpy as np

from .._files import atomic_path
from ..control import AdaptationParams, AdaptiveFuzzyController, SupervisoryParams
from ..sim import SimulationOptions, simulate
from ..specs import parse_plant, parse_reference
from . import _args
from ._help import HelpFormatter


def add_parser(sub) -> None:
    p = sub.add_parser(
        "simulate",
        help="simulate a controller on a plant and print the IAE",
        description="Simulate CONTROLLER on a plant tracking a reference (Algorithm 1); print the IAE (eq. 11) "
        "and write the tracking plot. Plant and reference specs: see harmonav.specs.",
        formatter_class=HelpFormatter,
    )
    p.add_argument("controller", help="controller file (JSON, format harmonav.controller)")
    p.add_argument(
        "--plant", default="integrator", help="e.g. integrator, linear:a=-1;-2,b=1, duffing, cart_pole"
    )
    p.add_argument(
        "--reference", default="sine:amplitude=1,omega=0.1", help="e.g. sine:amplitude=1,omega=0.5"
    )
    p.add_argument("--t-final", type=_args.positive, default=100.0, help="plant simulation time PST [s]")
    p.add_argument("--dt", type=_args.positive, default=1.0, help="sampling time [s]")
    p.add_argument("--substeps", type=_args.integer(1, 10_000), default=1, help="RK4 steps per sampling step")
    p.add_argument("--q0", type=_args.finite, nargs="+", default=None, help="initial plant state")
    p.add_argument("--no-adaptation", action="store_true", help="switch eq. 9 off")
    p.add_argument("--no-supervisory", action="store_true", help="switch u_s (eq. 8) off")
    p.add_argument("--plot", default="simulation.png", help="tracking plot to write ('' for none)")
    p.add_argument("--csv", default="", help="write the traces to this CSV file")
    p.set_defaults(run=run)


def run(args) -> int:
    controller = AdaptiveFuzzyController.load(args.controller)
    if args.no_adaptation:
        a = controller.adaptation
        controller = controller.with_adaptation(
            AdaptationParams(enabled=False, gain=a.gain, mode=a.mode, theta_bound=a.theta_bound)
        )
    if args.no_supervisory:
        s = controller.supervisory
        controller = controller.with_supervisory(
            SupervisoryParams(enabled=False, v_bar=s.v_bar, f_upper=s.f_upper, b_lower=s.b_lower)
        )
    plant = parse_plant(args.plant)
    reference = parse_reference(args.reference)
    options = SimulationOptions(
        t_final=args.t_final,
        dt=args.dt,
        substeps=args.substeps,
        record=bool(
            args.plot or args.csv
        ),  # the traces only for what is written (--plot '' runs without them)
        q0=None if args.q0 is None else np.array(args.q0, dtype=float),
    )
    result = simulate(controller, plant, reference, options)
    if result.diverged:
        print(f"IAE = inf (diverged at step {result.diverged_step})")
    else:
        print(f"IAE = {result.iae:.6g}")
    if args.csv:
        write_traces_csv(result, args.csv)
    if args.plot:
        from ..plots import plot_tracking, save_figure

        save_figure(plot_tracking(result, controller, title=f"{args.controller} on {args.plant}"), args.plot)
        print(f"plot written to {args.plot}")
    return 1 if result.diverged else 0


def write_traces_csv(result, path: str) -> None:

    tr = result.traces
    n = tr.q.shape[1]
    cols = [
        tr.t[:, None],
        tr.r,
        tr.q,
        tr.e[:, None],
        tr.u[:, None],
        tr.u_c[:, None],
        tr.u_s[:, None],
        tr.v_e[:, None],
    ]
    header = (
        ["t"]
        + [f"r{d}" for d in range(tr.r.shape[1])]
        + [f"q{i}" for i in range(n)]
        + ["e", "u", "u_c", "u_s", "v_e"]
    )
    data = np.hstack(cols)
    with atomic_path(path) as tmp:
        np.savetxt(tmp, data, delimiter=",", header=",".join(header), comments="", fmt="%.17g")
