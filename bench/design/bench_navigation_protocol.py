"""Designed pairs in the navigation loop: the paper's protocol against the navigation protocol.

Usage: python bench/design/bench_navigation_protocol.py [--seeds 3] [--old-pair FILE] [--barn 60]

1. Design time of one x/y pair (DyHS-HASBA-Pref, HMS 10, 200 improvisations, one thread)
   with each protocol.
2. Tracking across sampling times: each protocol's pair on each protocol's test
   references, at that protocol's dt (the integrator plant of eq. 23).
3. Navigation of environments I and II (harmonav navigate's set-up: robot width 0.4 m,
   floor-map planner, odometry): the preset pair, pairs of each protocol at their own
   dt and v_ref (from their metadata), and, with --old-pair, a pair without metadata
   (v_ref then follows its input range).
4. With --barn N: N BARN scenes (every 300/N-th, robot width 0.43 m, two threads) with the
   preset pair and the navigation protocol's pairs, and with those of the navigation
   protocol without the r_m' input range bound (rate_range_min = 0).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from harmonav import design, nav
from harmonav.control import ControllerPair


def navigate(pair, world: str, cfg=None) -> tuple[str, float, float, int, float, float]:
    cfg = nav.default_config(controllers=pair) if cfg is None else cfg
    r = nav.Navigator(nav.example_world(world), pair, nav.default_camera(), cfg).run()
    return r.outcome.name, r.iae, r.time, r.looks, cfg.loop.dt, r.reference_speed


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=3, help="designs per protocol")
    ap.add_argument(
        "--old-pair", default="", help="a pair file without sampling_time/reference_speed metadata"
    )
    ap.add_argument("--barn", type=int, default=0, help="BARN scenes of part 4 (0: skip)")
    args = ap.parse_args()
    cpu = subprocess.run(
        ["sh", "-c", "lscpu | grep 'Model name'"], capture_output=True, text=True
    ).stdout.strip()
    print(
        f"machine: nproc {os.cpu_count()}, {cpu or platform.processor()}, Python {platform.python_version()}"
    )
    protocols = {"paper": design.Protocol(), "navigation": design.Protocol.navigation()}

    print("\n1. design time of one pair (DyHS-HASBA-Pref, one thread)")
    pairs: dict[str, list] = {}
    for name, p in protocols.items():
        times = []
        pairs[name] = []
        for s in range(args.seeds):
            t0 = time.perf_counter()
            pairs[name].append(design.design_pair("DyHS-HASBA-Pref", p, seed=s).pair)
            times.append(time.perf_counter() - t0)
        print(
            f"  {name:10s} dt {p.dt:g} s, PST {p.plant_simulation_time():g} s per evaluation: "
            f"{np.median(times):.3f} s per pair (median of {args.seeds})"
        )

    print("\n2. test IAE (mean over the test references, median over the pairs) across protocols")
    print("  | designed with \\ evaluated on | paper (dt 1 s, 0.15 m/s) | navigation (dt 0.1 s, 0.4 m/s) |")
    for name in protocols:
        cells = []
        for q in protocols.values():
            v = [design.evaluate_pair(pp, q.test_paths(), q.dt)["iae"] for pp in pairs[name]]
            cells.append(f"{np.median(v):.3f}")
        print(f"  | {name} | {' | '.join(cells)} |")

    print("\n3. navigation (robot width 0.4 m, floor map, odometry)")
    rows = [("preset pair", nav.default_controllers())]
    if args.old_pair:
        rows.append((f"{os.path.basename(args.old_pair)} (no metadata)", ControllerPair.load(args.old_pair)))
    for name in protocols:
        rows += [(f"{name} protocol, seed {s}", pp) for s, pp in enumerate(pairs[name])]
    print("  | pair | dt [s] | v_ref [m/s] | environment_1 | environment_2 |")
    for label, pair in rows:
        res = [navigate(pair, w) for w in ("environment_1", "environment_2")]
        cells = [f"{o}, IAE {iae:.2f}, {t:.0f} s, {looks} looks" for o, iae, t, looks, _, _ in res]
        print(f"  | {label} | {res[0][4]:g} | {res[0][5]:.2f} | {cells[0]} | {cells[1]} |")
    if args.barn > 0:
        step = max(1, 300 // args.barn)
        worlds = [nav.barn_world(i) for i in range(0, 300, step)][: args.barn]
        print(f"\n4. {len(worlds)} BARN scenes (every {step}th), robot width 0.43 m")
        unbounded = design.Protocol.navigation(rate_range_min=0.0)
        sets = [("preset pair", [nav.default_controllers()])]
        sets.append(("navigation protocol", pairs["navigation"]))
        sets.append(
            (
                "navigation protocol, r_m' range not bounded",
                [design.design_pair("DyHS-HASBA-Pref", unbounded, seed=s).pair for s in range(args.seeds)],
            )
        )
        print("  | pairs | success per pair | collisions | timeouts |")
        for label, group in sets:
            ok, coll, tout = [], 0, 0
            for pair in group:
                cfg = nav.barn_config(controllers=pair)
                with ThreadPoolExecutor(2) as ex:
                    rs = list(
                        ex.map(
                            lambda w, c=cfg, p=pair: nav.Navigator(w, p, nav.default_camera(), c).run(),
                            worlds,
                        )
                    )
                c = Counter(r.outcome.name for r in rs)
                ok.append(f"{100 * c['reached_goal'] / len(rs):.1f} %")
                coll += c["collision"]
                tout += c["timeout"]
            print(f"  | {label} | {', '.join(ok)} | {coll} | {tout} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
