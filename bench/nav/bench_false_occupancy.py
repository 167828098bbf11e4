"""False occupancy of the floor map: occupied cells that no obstacle stands near.

Usage: python bench/nav/bench_false_occupancy.py [--count 70] [--seed 5150] [--jobs 2]
       [--floor-model both] [--threshold 0.1] [--examples] [--feedback odometry|true_pose]

The world set: ``--count`` worlds generated with ``--seed`` from the seven families whose
obstacles stand still (:mod:`harmonav.nav.families`: clutter, slalom, doors, u_turn,
patterned, camouflage, lighting, taken in turn), and with ``--examples`` also the example
worlds ``environment_1`` and ``environment_2``. Each world is navigated once with the
defaults (the preset pair, 0.43 m robot, camera only) and its floor map kept; at the end of
the run an occupied cell (log-odds > 0) whose centre lies more than ``--threshold`` (0.1 m)
from every obstacle's surface, wherever the obstacle stood during the run, is false
occupancy. The figure is the share of such cells among all occupied cells, per family and
over the whole set, and the largest distance seen. Cell centres lie up to 3.5 cm from the
obstacle foot a cell holds, so the measure is the stricter one. A cell near where a moving
obstacle stood at some time of the run, but not where it stands at the start, is its trail:
counted apart (the ``trail`` column), not as false occupancy, since the camera did see
something there (environment_2's mover is the only moving obstacle of the set).
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from harmonav import nav
from harmonav.nav.families import FAMILIES, generate_worlds, world_family

STATIC_FAMILIES = tuple(f for f in FAMILIES if f != "movers")


#: The times a moving obstacle's places are sampled at over a run [s].
TRAIL_STEP = 0.1


def false_occupancy(world, snapshot, threshold: float, duration: float = 0.0) -> tuple[int, int, float, int]:
    """(occupied cells, those farther than `threshold` from every obstacle at every time of the
    run, the largest such distance [m], the cells near a moving obstacle's place at some time of
    the run but not at its start: its trail)."""
    rows, cols = np.nonzero(np.asarray(snapshot.log_odds) > 0.0)
    origin, res = np.asarray(snapshot.origin), snapshot.resolution
    moving = any(o.motion.kind != nav.MotionKind.none for o in world.obstacles)
    times = np.arange(TRAIL_STEP, duration + TRAIL_STEP, TRAIL_STEP) if moving else np.zeros(0)
    far, trail, worst = 0, 0, 0.0
    for r, c in zip(rows, cols, strict=True):
        centre = origin + res * np.array([c + 0.5, r + 0.5])
        d = world.clearance(centre, 0.0)
        if d > threshold and times.size:
            d_any = min(world.clearance(centre, float(t)) for t in times)
            if d_any <= threshold:
                trail += 1
                continue
            d = min(d, d_any)
        worst = max(worst, d)
        far += d > threshold
    return len(rows), int(far), worst, trail


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--count", type=int, default=70, help="generated worlds, the static families in turn")
    ap.add_argument("--seed", type=int, default=5150, help="generator seed")
    ap.add_argument("--jobs", type=int, default=2, help="worlds navigated at once (threads)")
    ap.add_argument(
        "--floor-model", default="", help="algorithm2, appearance, both or auto (default: the loop's)"
    )
    ap.add_argument("--threshold", type=float, default=0.1, help="false beyond this from every obstacle [m]")
    ap.add_argument("--examples", action="store_true", help="also environment_1 and environment_2")
    ap.add_argument(
        "--feedback",
        choices=("odometry", "true_pose"),
        default="odometry",
        help="the pose the map is built in: the odometry's (the loop's default; its drift counts "
        "as false occupancy too) or the true one (the camera reading alone)",
    )
    args = ap.parse_args()

    worlds = [fw.world for fw in generate_worlds(args.count, args.seed, STATIC_FAMILIES)]
    if args.examples:
        worlds += [nav.example_world("environment_1"), nav.example_world("environment_2")]
    camera = nav.default_camera()
    controllers = nav.default_controllers()
    cfg = nav.default_config(robot_width=nav.BARN_ROBOT_WIDTH)
    cfg.loop.keep_map = True
    cfg.loop.feedback = nav.Feedback.__members__[args.feedback]
    if args.floor_model:
        look = cfg.look
        look.floor_model = nav.FloorModel.__members__[args.floor_model]
        cfg.look = look

    def one(world):
        r = nav.Navigator(world, controllers, camera, cfg).run()
        return r, false_occupancy(world, r.map, args.threshold, r.time)

    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        out = list(pool.map(one, worlds))
    wall = time.perf_counter() - t0

    groups: dict[str, list] = {}
    for w, (r, counts) in zip(worlds, out, strict=True):
        fam = world_family(w) if world_family(w) != "other" else w.name
        groups.setdefault(fam, []).append((r, counts))
    print(
        f"False occupancy (cells > {args.threshold:g} m from every obstacle, of all occupied cells): "
        f"{len(worlds)} worlds, seed {args.seed}, floor model {cfg.look.floor_model.name}, "
        f"map built on the {args.feedback.replace('_', ' ')}; "
        f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, {args.jobs} threads, "
        f"{wall:.1f} s\n"
    )
    print("| worlds | runs | reached | occupied cells | false | share | farthest [m] | trail |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    total = [0, 0, 0, 0, 0.0, 0]
    for fam, items in groups.items():
        occ = sum(c[0] for _, c in items)
        far = sum(c[1] for _, c in items)
        worst = max(c[2] for _, c in items)
        trail = sum(c[3] for _, c in items)
        reached = sum(r.success for r, _ in items)
        print(
            f"| {fam} | {len(items)} | {reached} | {occ} | {far} | {100 * far / max(occ, 1):.2f} % "
            f"| {worst:.2f} | {trail} |"
        )
        total = [
            total[0] + len(items),
            total[1] + reached,
            total[2] + occ,
            total[3] + far,
            max(total[4], worst),
            total[5] + trail,
        ]
    print(
        f"| all | {total[0]} | {total[1]} | {total[2]} | {total[3]} | "
        f"{100 * total[3] / max(total[2], 1):.2f} % | {total[4]:.2f} | {total[5]} |"
    )


if __name__ == "__main__":
    main()
