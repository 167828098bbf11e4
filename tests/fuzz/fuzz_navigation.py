"""Fuzz target: the navigation entry points (worlds, the renderer, the loop) with random
small worlds, poses and loop settings. A call may refuse only with ConfigError; a run
must end (within its time limit) with an outcome and a message, never crash or hang.

    python tests/fuzz/fuzz_navigation.py -max_total_time=60 /tmp/corpus tests/fuzz/corpus/navigation
"""

from __future__ import annotations

import math
import sys

import atheris
import numpy as np

with atheris.instrument_imports(include=["harmonav"]):
    from harmonav import ConfigError, nav
    from harmonav.sim import Pose

_CAMERA = nav.default_camera(width=64, height=48)
_PAIR = nav.default_controllers()
_RENDERER = nav.Renderer(_CAMERA)


def _number(fdp, lo=-20.0, hi=20.0) -> float:
    return fdp.PickValueInList(
        [fdp.ConsumeFloatInRange(lo, hi), fdp.ConsumeFloatInRange(lo, hi), math.nan, 1e300]
    )


def _world(fdp) -> nav.World:
    obstacles = []
    for _ in range(fdp.ConsumeIntInRange(0, 12)):
        if fdp.ConsumeBool():
            obstacles.append([_number(fdp), _number(fdp), _number(fdp, -0.5, 2.0)])
        else:
            obstacles.append(
                {
                    "shape": "box",
                    "position": [_number(fdp), _number(fdp)],
                    "size": [_number(fdp, -1, 3), _number(fdp, -1, 3)],
                    "yaw": _number(fdp),
                }
            )
    text = {
        "format": "harmonav.world",
        "version": 1,
        "start": [_number(fdp), _number(fdp), _number(fdp, -7, 7)],
        "goal": [_number(fdp), _number(fdp)],
        "goal_tolerance": _number(fdp, -0.5, 2.0),
        "obstacles": obstacles,
    }
    import json

    return nav.world_from_json(json.dumps(text), "fuzz.json")


def test_one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    try:
        world = _world(fdp)
        which = fdp.ConsumeIntInRange(0, 2)
        if which == 0:
            frame = _RENDERER.render(
                world, Pose(x=_number(fdp), y=_number(fdp), phi=_number(fdp)), t=_number(fdp)
            )
            assert frame.shape == (_CAMERA.height, _CAMERA.width, 3)
        else:
            cfg = nav.default_config(controllers=_PAIR, planner=fdp.PickValueInList(["floor_map", "image"]))
            cfg.loop.time_limit = fdp.ConsumeFloatInRange(0.05, 4.0)
            cfg.loop.dt = fdp.PickValueInList([0.1, 0.05, 0.3, fdp.ConsumeFloatInRange(-1.0, 1.0)])
            cfg.loop.speed = fdp.PickValueInList([0.4, fdp.ConsumeFloatInRange(-1.0, 3.0)])
            result = nav.Navigator(world, _PAIR, _CAMERA, cfg).run()
            assert result.outcome is not None
            assert result.success or result.message
            assert np.isfinite(result.time)
    except ConfigError:
        pass


if __name__ == "__main__":
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
