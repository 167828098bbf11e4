"""Navigation at slower sampling: Algorithm 3's turns held for the step or settled on the heading.

Usage: python bench/nav/bench_sampling_time.py

environment_1, robot width 0.3 m, the preset controller pair; each cell is one run (the
simulation is deterministic): outcome and the paper's IAE between planned and travelled path.
"""

from __future__ import annotations

from harmonav import nav

SHORT = {"reached_goal": "reached", "collision": "collision", "timeout": "timeout", "no_path": "no path"}


def main() -> int:
    world = nav.example_world("environment_1")
    print("| dt [s] | held, image | held, floor map | settle, image | settle, floor map |")
    print("| --- | --- | --- | --- | --- |")
    for dt in (1.0, 0.5, 0.2, 0.1):
        row = [f"{dt:g}"]
        for turns in ("held", "settle"):
            for planner in ("image", "floor_map"):
                cfg = nav.default_config(robot_width=0.3, planner=planner)
                cfg.loop.dt = dt
                cfg.track.turns = nav.TurnMode.__members__[turns]
                r = nav.Navigator(world, nav.default_controllers(), nav.default_camera(), cfg).run()
                row.append(f"{SHORT.get(r.outcome.name, r.outcome.name)} (IAE {r.iae:.2f})")
        print("| " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
