"""Goals reached against the floor map's `occupied_range`, on freshly generated worlds.

Usage: python bench/nav/bench_occupied_range.py [--seed 777001] [--count 20]
       [--families doors,slalom,clutter] [--ranges 2.0,3.0] [--jobs 2]

Each world of ``--count`` per family, generated with ``--seed`` (:mod:`harmonav.nav.families`,
robot width 0.43 m), is navigated with the defaults (the preset pair, camera only) once per
range in ``--ranges`` (`FloorMapParams.occupied_range`, obstacle feet mapped up to that far
from the camera's foot point). Prints per family and range the outcomes and the worlds not
reached. Pick a seed never used before to quote a figure.
"""

from __future__ import annotations

import argparse
import collections
import os
import platform
import time
from concurrent.futures import ProcessPoolExecutor

from harmonav import nav
from harmonav.nav.families import FAMILIES, generate_world


def run(job: tuple[str, int, int, float]) -> tuple[str, int, float, str, str]:
    family, seed, index, occupied_range = job
    world = generate_world(family, seed, index, robot_width=0.43).world
    cfg = nav.default_config(robot_width=0.43)
    cfg.map.occupied_range = occupied_range
    r = nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()
    return family, index, occupied_range, r.outcome.name, r.message


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=777001)
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--families", default="doors,slalom,clutter")
    ap.add_argument("--ranges", default="2.0,3.0")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    families = a.families.split(",")
    for f in families:
        if f not in FAMILIES:
            ap.error(f"--families: unknown family {f!r} (one of {', '.join(FAMILIES)})")
    ranges = [float(x) for x in a.ranges.split(",")]
    jobs = [(f, a.seed, i, r) for f in families for i in range(a.count) for r in ranges]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(a.jobs) as ex:
        results = list(ex.map(run, jobs))
    print(f"# {platform.node()}, {os.cpu_count()} cores, {a.jobs} jobs, {time.perf_counter() - t0:.1f} s")
    for f in families:
        for r in ranges:
            mine = [x for x in results if x[0] == f and x[2] == r]
            counts = collections.Counter(x[3] for x in mine)
            missed = [(x[1], x[3]) for x in mine if x[3] != "reached_goal"]
            print(f"{f:10s} occupied_range {r:.2f}: {dict(counts)}  not reached: {missed}")


if __name__ == "__main__":
    main()
