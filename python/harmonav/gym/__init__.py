"""A Gymnasium environment of the simulated camera robot (docs/gym.md).

``import harmonav.gym`` registers ``harmonav/Navigation-v0``::

    import gymnasium
    import harmonav.gym

    env = gymnasium.make("harmonav/Navigation-v0", worlds="barn")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Observations are the camera image (optionally Algorithm 2's binary image and the odometry
pose), actions the wheel speeds or the two controllers' (u_x, u_y) through Algorithm 3; the
reward is :class:`Reward`. :class:`PilotPolicy` is the paper's navigation loop as a policy:
it makes the run of ``harmonav navigate`` on the same world (examples/03_gym.py).
"""

from __future__ import annotations

import gymnasium

from .env import DRIVE, LOOK, WAIT, NavigationEnv, Reward
from .policy import PilotPolicy
from .worlds import GENERATED, WorldSource, world_source

__all__ = [
    "DRIVE",
    "ENV_ID",
    "GENERATED",
    "LOOK",
    "WAIT",
    "NavigationEnv",
    "PilotPolicy",
    "Reward",
    "WorldSource",
    "world_source",
]

#: The registered id.
ENV_ID = "harmonav/Navigation-v0"

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="harmonav.gym.env:NavigationEnv", nondeterministic=False)
