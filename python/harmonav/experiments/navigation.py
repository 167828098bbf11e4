"""The navigation case study of Tables 1 and 2: each designed pair navigates the simulated
environments I and II (the worlds ``environment_1`` and ``environment_2`` that stand for the
paper's real test environments, Figs. 3-4).

Every run navigates with the settings of ``harmonav navigate`` (robot width 0.4 m, the
floor-map planner, encoder odometry, Algorithm 3's turns settling on the heading, time
limit 300 s), stopped as a timeout after 40 s without progress, on the robot the pair was
designed for, and with the sampling time, reference speed and first-step rate it was designed
for (its metadata; :func:`harmonav.nav.default_config` with ``controllers=pair``). The measure is the paper's: the IAE between the planned and the
travelled path: :attr:`harmonav.nav.NavResult.iae_path` (the distance to the planned path),
with the axes IAE (:attr:`~harmonav.nav.NavResult.iae`) and the distance IAE beside it.
"""

from __future__ import annotations

import time

from .._files import finite_or_none

__all__ = [
    "ENVIRONMENTS",
    "ENVIRONMENT_LABELS",
    "STALL_TIME",
    "environment_iae",
    "navigate_environment",
]

#: The worlds of the navigation case study, in the order of the paper's tables.
ENVIRONMENTS: tuple[str, ...] = ("environment_1", "environment_2")
#: Their names in the paper's tables.
ENVIRONMENT_LABELS = {"environment_1": "Environment-I", "environment_2": "Environment-II"}


#: The case study ends a run that has not come 0.25 m closer to the goal within this long
#: (``NavParams.stall_time``) as a timeout: see docs/design.md, "The navigation case study".
STALL_TIME = 40.0


def navigate_environment(
    pair, world: str, *, robot_width: float = 0.4, stall_time: float = STALL_TIME
) -> dict:
    """One navigation of `pair` in the packaged world (or world file) `world`, at the pair's
    own dt and v_ref; the result as a JSON-ready dict. `stall_time` = 0 lets every run go on
    to the time limit."""
    from ..nav import Navigator, default_camera, default_config, example_world, pair_settings

    t0 = time.perf_counter()
    w = example_world(world)
    cfg = default_config(robot_width=robot_width, controllers=pair, robot=pair_settings(pair).robot)
    cfg.loop.stall_time = stall_time
    r = Navigator(w, pair, default_camera(), cfg).run()
    return {
        "outcome": r.outcome.name,
        "message": r.message,
        "success": bool(r.success),
        "iae": float(r.iae),  # axes IAE: |r_x - x| + |r_y - y|
        "iae_x": float(r.iae_x),
        "iae_y": float(r.iae_y),
        "iae_distance": float(r.iae_distance),  # to the step's reference point
        "iae_path": float(r.iae_path),  # to the look's planned path: the paper's navigation IAE
        "time_s": float(r.time),
        "path_length_m": float(r.path_length),
        "min_clearance_m": finite_or_none(float(r.min_clearance)),
        "looks": int(r.looks),
        "dt_s": float(cfg.loop.dt),
        "v_ref_m_per_s": float(r.reference_speed),
        "seconds": time.perf_counter() - t0,
    }


def environment_iae(record: dict, world: str) -> float:
    """The navigation IAE of a run in `world` (path IAE, the distance to the planned path): +inf
    when the run did not reach the goal (worse than any run that did), NaN when the world was
    not navigated."""
    env = (record.get("environments") or {}).get(world)
    if env is None:
        return float("nan")
    return float(env["iae_path"]) if env["success"] else float("inf")
