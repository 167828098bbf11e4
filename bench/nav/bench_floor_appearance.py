"""Goals reached and collisions against the floor appearance model's parameters, on generated worlds.

Usage: python bench/nav/bench_floor_appearance.py [--seed 4243] [--count 60]
       [--families patterned] [--variants "chroma_bins=32;chroma_bins=48"] [--jobs 2]

``--count`` worlds generated with ``--seed`` from ``--families`` (comma-separated, taken in
turn as ``harmonav bench worlds`` takes them; ``static``: the seven families whose obstacles
stand still), each navigated with the defaults (the preset pair, 0.43 m robot, camera only)
once per variant of ``--variants``: semicolon-separated, each a comma-separated list of
``field=value`` of `vision.FloorAppearanceParams` (an empty variant: the defaults). Prints per
variant and family the worlds reached and the collisions, and the worlds not reached. Pick a
seed never used before to quote a figure.
"""

from __future__ import annotations

import argparse
import collections
import os
import platform
import time
from concurrent.futures import ThreadPoolExecutor

from harmonav import nav
from harmonav.nav.families import FAMILIES, generate_worlds, world_family
from harmonav.vision import FloorAppearanceParams

STATIC = tuple(f for f in FAMILIES if f != "movers")


def parse_variant(text: str) -> dict[str, float]:
    """``"chroma_bins=48,min_share=0.002"`` -> {"chroma_bins": 48, "min_share": 0.002}."""
    out: dict[str, float] = {}
    for item in filter(None, (x.strip() for x in text.split(","))):
        name, sep, value = item.partition("=")
        if not sep or name not in FloorAppearanceParams.fields:
            raise ValueError(
                f"{item!r}: expected field=value, field one of {', '.join(FloorAppearanceParams.fields)}"
            )
        current = getattr(FloorAppearanceParams(), name)
        out[name] = type(current)(float(value)) if isinstance(current, int) else float(value)
    return out


def run(job):
    world, variant = job
    cfg = nav.default_config(robot_width=0.43)
    look = cfg.look
    look.appearance = look.appearance.replace(**variant)
    cfg.look = look
    r = nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()
    return world_family(world), world.name, r.outcome.name


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=4243)
    ap.add_argument("--count", type=int, default=60)
    ap.add_argument("--families", default="patterned", help="comma-separated, or 'static'")
    ap.add_argument("--variants", default="chroma_bins=32;chroma_bins=48")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    families = STATIC if a.families == "static" else tuple(a.families.split(","))
    for f in families:
        if f not in FAMILIES:
            ap.error(f"--families: unknown family {f!r} (one of {', '.join(FAMILIES)}, or static)")
    try:
        variants = [parse_variant(v) for v in a.variants.split(";")]
    except ValueError as e:
        ap.error(f"--variants: {e}")
    worlds = [fw.world for fw in generate_worlds(a.count, a.seed, families)]
    jobs = [(w, v) for v in variants for w in worlds]
    t0 = time.perf_counter()
    with ThreadPoolExecutor(max(1, a.jobs)) as ex:  # Navigator.run releases the GIL
        results = list(ex.map(run, jobs))
    print(
        f"# {len(worlds)} worlds of seed {a.seed} ({', '.join(families)}); "
        f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, {a.jobs} threads, "
        f"{time.perf_counter() - t0:.1f} s"
    )
    n = len(worlds)
    for i, v in enumerate(variants):
        mine = results[i * n : (i + 1) * n]
        label = ", ".join(f"{k}={x}" for k, x in v.items()) or "defaults"
        for fam in dict.fromkeys(x[0] for x in mine):
            got = collections.Counter(x[2] for x in mine if x[0] == fam)
            reached = got.pop("reached_goal", 0)
            print(f"{label:24s} {fam:11s} reached {reached}/{reached + sum(got.values())}  {dict(got)}")
        missed = [f"{x[1]} ({x[2]})" for x in mine if x[2] != "reached_goal"]
        print(f"{label:24s} not reached: {', '.join(missed) or '-'}")


if __name__ == "__main__":
    main()
