"""Where collisions with moving obstacles come from: the `movers` family, the watch on and off.

Usage: python bench/nav/bench_movers.py [--seed 1234] [--count 20] [--jobs 2] [--modes on,off]
       [--set movers.max_look_gap=3 ...]

Each world of ``--count``, generated with ``--seed`` (:mod:`harmonav.nav.families`, family
``movers``, robot width 0.43 m), is navigated with the defaults (the preset pair, camera only)
once with the moving-obstacle watch on (`cfg.movers.enabled`) and once with it off. Per run the
outcome; per collision its kind:

- ``driving``: the wheels were commanded to move forward at the collision (the last step's wheel
  speeds), ``backing``: to move back (stepping out of a mover's way onto floor the camera does not
  see), ``standing``: they were stopped (a mover ran into the robot giving way);
- ``in view``: the obstacle hit was in the camera's field of view at the last look before
  (`NavResult.collision_in_view`, the simulator placing it by its motion at that look's time);
- ``toward``: the robot drove toward the obstacle at the contact (`collision_robot_speed` > 0.02 m/s);
- the loop's action at the last look (track, give_way, step_aside, ...).

Prints a table per kind and mode, then every collision and safe stop. Pick a seed never used
before to quote a figure.
"""

from __future__ import annotations

import argparse
import collections
import math
import os
import platform
import time
from concurrent.futures import ProcessPoolExecutor

from harmonav import nav
from harmonav.nav.families import generate_world


def classify(world: nav.World, r: nav.NavResult) -> dict:
    """The outcome of run `r` on `world`, and for a collision its kind (see the module's text)."""
    out = {"outcome": r.outcome.name, "message": r.message, "time": r.time, "give_way": r.give_way_time}
    if r.outcome.name != "collision":
        return out
    st = r.steps
    n = len(st["t"])
    commanded = max(abs(st["v_left"][-1]), abs(st["v_right"][-1])) if n else 0.0
    standing = "standing still" in r.message or commanded < 1e-9
    o = world.obstacles[r.collided_with] if r.collided_with >= 0 else None
    bearing = 0.0
    if o is not None and n:
        p = o.position_at(r.time)
        x, y, phi = st["x"][-1], st["y"][-1], st["phi"][-1]
        bearing = math.degrees(math.remainder(math.atan2(p[1] - y, p[0] - x) - phi, 2 * math.pi))
    drive = 0.5 * (st["v_left"][-1] + st["v_right"][-1]) if n else 0.0
    last = r.looks_log[len(r.looks_log) - 1] if r.looks else None
    out.update(
        kind="standing" if standing else "backing" if drive < 0 else "driving",
        in_view=bool(r.collision_in_view),
        moving=bool(r.collision_moving),
        toward=r.collision_robot_speed > 0.02,
        robot_speed=r.collision_robot_speed,
        mover_speed=o.motion.speed if o is not None else 0.0,
        motion=o.motion.kind.name if o is not None else "",
        bearing=bearing,
        drive=drive,
        last_action=last.action if last is not None else "",
        since_look=r.time - last.t if last is not None else 0.0,
    )
    return out


def configure(cfg: nav.NavConfig, settings: list[str]) -> None:
    """Sets ``stage.field=value`` entries (``movers.max_look_gap=3``) on `cfg`, typed as the field."""
    for item in settings:
        key, _, text = item.partition("=")
        stage, _, field = key.partition(".")
        params = getattr(cfg, stage)
        old = getattr(params, field)
        value = text in ("1", "true", "on") if isinstance(old, bool) else type(old)(float(text))
        setattr(params, field, value)
        setattr(cfg, stage, params)


def run(job: tuple[int, int, bool, tuple[str, ...]]) -> dict:
    seed, index, enabled, settings = job
    world = generate_world("movers", seed, index, robot_width=0.43).world
    cfg = nav.default_config(robot_width=0.43)
    configure(cfg, list(settings))
    cfg.movers.enabled = enabled
    r = nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()
    return {"index": index, "enabled": enabled, **classify(world, r)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1234)
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--modes", default="on,off", help="which watch settings to run: on, off or both")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        help="stage.field=value on the defaults, e.g. movers.max_look_gap=3",
    )
    a = ap.parse_args()
    modes = [m == "on" for m in a.modes.split(",")]
    jobs = [(a.seed, i, m, tuple(a.set)) for m in modes for i in range(a.count)]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(a.jobs) as ex:
        results = list(ex.map(run, jobs))
    load = os.getloadavg()
    print(
        f"# {platform.node()}, {os.cpu_count()} cores, {a.jobs} jobs, {time.perf_counter() - t0:.1f} s, "
        f"load {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; seed {a.seed}, {a.count} worlds"
        + (f"; {', '.join(a.set)}" if a.set else "")
    )
    for m in modes:
        mine = [x for x in results if x["enabled"] == m]
        counts = collections.Counter(x["outcome"] for x in mine)
        hits = [x for x in mine if x["outcome"] == "collision"]
        print(f"\nwatch {'on' if m else 'off'}: {dict(counts)}  collisions {len(hits)}/{len(mine)}")
        kinds = collections.Counter((x["kind"], x["in_view"], x["toward"]) for x in hits)
        print(f"  {'kind':9s} {'in view':8s} {'toward':7s} count")
        for (kind, in_view, toward), c in sorted(kinds.items()):
            print(f"  {kind:9s} {str(in_view):8s} {str(toward):7s} {c}")
        side = collections.Counter(
            (
                "behind" if abs(x["bearing"]) > 90 else "side" if abs(x["bearing"]) > 45 else "ahead",
                x["last_action"],
            )
            for x in hits
        )
        print(
            "  where the obstacle hit stood (bearing: ahead < 45 deg < side < 90 deg < behind), last look's action:"
        )
        for (where, action), c in sorted(side.items()):
            print(f"    {where:7s} {action:12s} {c}")
        bad = sum(x["kind"] != "standing" and x["in_view"] and x["toward"] for x in hits)
        print(f"  driven into an obstacle in view: {bad}")
        for x in hits:
            print(
                f"  #{x['index']:3d} {x['kind']:8s} in_view={x['in_view']!s:5s} moving={x['moving']!s:5s} "
                f"toward {x['robot_speed']:+.2f} m/s, driving {x['drive']:+.2f} m/s; {x['motion']} mover "
                f"{x['mover_speed']:.2f} m/s at bearing {x['bearing']:+4.0f} deg; last look {x['last_action']} "
                f"{x['since_look']:.1f} s before; t {x['time']:.1f} s"
            )
        for x in mine:
            if x["outcome"] not in ("collision", "reached_goal"):
                print(f"  #{x['index']:3d} {x['outcome']}: {x['message']}")


if __name__ == "__main__":
    main()
