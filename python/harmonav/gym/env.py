"""``harmonav/Navigation-v0``: the simulated robot of ``harmonav navigate`` as a Gymnasium
environment (docs/gym.md).

The environment steps the simulator's own platform (:class:`harmonav.nav.SimulatedPlatform`,
the code ``Navigator.run`` drives): a step holds wheel speeds with ``drive`` and the camera
frames are its ``capture``.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from .. import ConfigError
from ..nav import NavConfig, Renderer, World, barn_config, default_camera, default_config
from ..robot import Odometry, WheelAction, WheelSpeeds, speed_heading, wheel_speeds, wrap_angle
from ..vision import CameraModel, FreeSide, Pipeline
from .worlds import WorldSource, world_source

__all__ = ["DRIVE", "LOOK", "WAIT", "NavigationEnv", "Reward"]

#: Kinds of a platform step (``step_mode="platform"``, the action's ``"kind"``).
DRIVE, LOOK, WAIT = 0, 1, 2
_KINDS = {"drive": DRIVE, "look": LOOK, "wait": WAIT}
_OBSERVABLE = ("image", "binary", "pose")
_POSE_BOUND = 1.0e4  # [m]: the pose observation's box (worlds are far smaller)


@dataclass(frozen=True)
class Reward:
    """The reward of a step (docs/gym.md)::

        r = progress * (d_before - d_after) - time * dt_step + goal * [goal reached] - collision * [collision]

    with d the true distance from the robot to the goal [m] and dt_step the simulated time
    the step took [s] (0 for a look)."""

    progress: float = 1.0  #: per metre closer to the goal [1/m]
    time: float = 0.05  #: per second of simulated time [1/s]
    goal: float = 10.0  #: on reaching the goal
    collision: float = 10.0  #: taken off on a collision

    def __post_init__(self):
        for name, value in asdict(self).items():
            if not (isinstance(value, (int, float)) and math.isfinite(value)):
                raise ConfigError(f"reward.{name}", f"must be a finite number, got {value!r}")


class NavigationEnv(gymnasium.Env):
    """The simulated camera robot of ``harmonav navigate`` in a world, step by step.

    Args:
        worlds: where each episode's world comes from (:func:`harmonav.gym.world_source`):
            ``"barn"`` (default, the 300 BARN scenes), ``"examples"``, ``"rooms"``, ``"fields"``,
            a folder of world files, a file, an example world's name, a World, a generator
            ``f(rng) -> World``, or a list of these. ``reset(seed=s)`` picks the same world for
            the same seed.
        config: the navigation set-up (NavConfig); default: :func:`harmonav.nav.barn_config`
            for ``worlds="barn"``, else :func:`harmonav.nav.default_config`. The platform uses
            its render, odometry, encoders, wheels, loop.robot_radius, loop.substeps,
            loop.dt (a sampling step), loop.time_limit and loop.feedback (the heading of
            ``action="controls"``); the binary image uses its pipeline.
        camera: the camera model (default :func:`harmonav.nav.default_camera`).
        action: ``"wheels"``: the wheel speeds (V_L, V_R) [m/s]; ``"controls"``: the two
            controllers' outputs (u_x, u_y) [m/s], turned into wheel speeds by eq. 24 and
            Algorithm 3 with the heading the robot knows (odometry, or the true heading with
            ``config.loop.feedback = true_pose``).
        observe: what the observation holds: ``"image"`` (the camera frame, H x W x 3 uint8, BGR),
            ``"binary"`` (Algorithm 2's image of it, H x W uint8, free floor 255), ``"pose"``
            (the odometry pose x [m], y [m], phi [rad] of eq. 25). With ``("image",)`` alone
            (the default) the observation is the image itself, otherwise a dict.
        step_mode: ``"sampling"`` (default): a step holds the action for one sampling time
            config.loop.dt, then takes a frame. ``"platform"``: a step is one call of the
            platform, the action a dict ``{"kind": DRIVE | LOOK | WAIT, "action": (2,),
            "duration": (1,)}``: drive (hold the action for `duration` [s]), look (take a
            frame; the image and binary image change only then) or wait (stand for
            `duration`); the navigation loop's own policy (:class:`PilotPolicy`) needs it.
        reward: the reward's weights (:class:`Reward`).
        max_steps: steps after which an episode is truncated (default: enough for the time
            limit: time_limit / dt + 1 sampling steps, 50 times that platform steps).
        render_mode: ``"rgb_array"``: ``render()`` gives the camera's view from the robot now
            (RGB), rendered apart from the observations.

    An episode ends (terminated) when the robot reaches the goal (true position within the
    world's goal tolerance), collides or the camera fails; it is truncated when a drive
    reaches config.loop.time_limit or after `max_steps`. ``info`` holds the simulation's
    truth: time [s], pose (true x, y, phi), clearance and min_clearance of the footprint [m],
    distance_to_goal [m], path_length [m], collided_with (obstacle index, -1: none), dp
    (encoder increments of the step [pulses]), platform_ok (False when the step's drive or
    frame failed: a collision, a camera failure), outcome (an Outcome name once the episode
    ended, else None), message, world (its name), steps.

    Not for sharing between threads (as any Gymnasium environment); the platform it steps is.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        worlds: Any = "barn",
        *,
        config: NavConfig | None = None,
        camera: CameraModel | None = None,
        action: str = "wheels",
        observe: str | Sequence[str] = ("image",),
        step_mode: str = "sampling",
        reward: Reward | None = None,
        max_steps: int | None = None,
        render_mode: str | None = None,
    ):
        super().__init__()
        self.worlds: WorldSource = world_source(worlds)
        if config is None:
            config = barn_config() if worlds == "barn" else default_config()
        if not isinstance(config, NavConfig):
            raise ConfigError(f"config: expected a harmonav.nav.NavConfig, got {type(config).__name__}")
        config.validate()
        self.config: NavConfig = config.replace()  # a copy: later edits of the caller's do not apply
        self.camera = default_camera() if camera is None else camera
        if action not in ("wheels", "controls"):
            raise ConfigError(f"action: expected 'wheels' or 'controls', got {action!r}")
        self.action_kind = action
        observe = (observe,) if isinstance(observe, str) else tuple(observe)
        bad = [o for o in observe if o not in _OBSERVABLE]
        if bad or not observe or len(set(observe)) != len(observe):
            raise ConfigError(
                f"observe: expected distinct names among {list(_OBSERVABLE)}, got {list(observe)}"
            )
        self.observe = observe
        if step_mode not in ("sampling", "platform"):
            raise ConfigError(f"step_mode: expected 'sampling' or 'platform', got {step_mode!r}")
        self.step_mode = step_mode
        self.reward_weights = Reward() if reward is None else reward
        if not isinstance(self.reward_weights, Reward):
            raise ConfigError(f"reward: expected a harmonav.gym.Reward, got {type(reward).__name__}")
        loop = self.config.loop
        sampling_steps = math.ceil(loop.time_limit / loop.dt) + 1
        if max_steps is None:
            max_steps = sampling_steps if step_mode == "sampling" else 50 * sampling_steps
        if not (isinstance(max_steps, (int, np.integer)) and max_steps >= 1):
            raise ConfigError(f"max_steps: must be an integer >= 1, got {max_steps!r}")
        self.max_steps = int(max_steps)
        if render_mode not in (None, "rgb_array"):
            raise ConfigError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": max(1, round(1.0 / loop.dt))}

        h, w = self.camera.height, self.camera.width
        vmax = float(self.config.wheels.max_wheel_speed)
        motion = spaces.Box(-vmax, vmax, shape=(2,), dtype=np.float64)
        if step_mode == "sampling":
            self.action_space = motion
        else:
            longest = max(loop.dt, self.config.look.look_time)
            self.action_space = spaces.Dict(
                {
                    "kind": spaces.Discrete(3),
                    "action": motion,
                    "duration": spaces.Box(0.0, longest, shape=(1,), dtype=np.float64),
                }
            )
        parts = {
            "image": spaces.Box(0, 255, shape=(h, w, 3), dtype=np.uint8),
            "binary": spaces.Box(0, 255, shape=(h, w), dtype=np.uint8),
            "pose": spaces.Box(
                np.array([-_POSE_BOUND, -_POSE_BOUND, -math.pi]),
                np.array([_POSE_BOUND, _POSE_BOUND, math.pi]),
                dtype=np.float64,
            ),
        }
        self._single = observe == ("image",)
        self.observation_space = (
            parts["image"] if self._single else spaces.Dict({k: parts[k] for k in observe})
        )

        self.world: World | None = None
        self._platform = None
        self._viewer = None  # render(): its own renderer, apart from the platform's frame stream
        self._policies: weakref.WeakSet = weakref.WeakSet()

    # ------------------------------------------------------------------ episodes
    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[Any, dict]:
        """Starts an episode: the robot at the world's start, time 0, the first frame taken.

        Args:
            seed: seeds the episode generator (the world drawn from `worlds`).
            options: ``{"world": ...}`` runs that world instead (a World, a file or example
                name, or an index into the listed worlds).

        Returns:
            (observation, info).
        """
        super().reset(seed=seed)
        from ..nav import SimulatedPlatform

        self._end_policies()
        options = options or {}
        unknown = set(options) - {"world"}
        if unknown:
            raise ConfigError(f"options: unknown key(s) {sorted(unknown)} (expected 'world')")
        if "world" in options:
            w = options["world"]
            world = self.worlds.get(int(w)) if isinstance(w, (int, np.integer)) else world_source(w).get(0)
        else:
            world = self.worlds.pick(self.np_random)
        self.world = world
        self._platform = SimulatedPlatform(world, self.camera, self.config)
        self._odometry = Odometry(self.config.odometry, world.start)
        self._pipeline = Pipeline(self.config.pipeline)
        self._free_side_fixed = self.config.pipeline.free_side != FreeSide.floor
        self._steps = 0
        self._outcome: str | None = None
        self._message = ""
        self._image = np.zeros((self.camera.height, self.camera.width, 3), np.uint8)
        self._binary = np.zeros(self._image.shape[:2], np.uint8)
        self._dp = (0.0, 0.0)
        self._call_ok = True
        self._look()
        return self._observation(), self._info()

    def step(self, action) -> tuple[Any, float, bool, bool, dict]:
        """One step: a sampling step (``step_mode="sampling"``) or one platform call.

        Returns:
            (observation, reward, terminated, truncated, info).

        Raises:
            ConfigError: a malformed action (wrong shape, non-finite, a negative duration).
            RuntimeError: before reset() or after the episode ended.
        """
        if self._platform is None:
            raise RuntimeError("reset() the environment before step()")
        if self._outcome is not None:
            raise RuntimeError(f"the episode has ended ({self._outcome}): reset() first")
        kind, motion, duration = self._parse(action)
        d_before = self._distance()
        t_before = self._platform.time
        self._dp = (0.0, 0.0)
        self._call_ok = True
        terminated = truncated = False
        if kind == DRIVE:
            ok = self._drive(motion, duration)
            terminated = not ok or self._distance() <= self.world.goal_tolerance
            if ok and terminated:
                self._end("reached_goal", "goal reached")
            if ok and self.step_mode == "sampling" and not terminated:
                terminated = not self._look()
            if not terminated and self._platform.time >= self.config.loop.time_limit:
                truncated = True
                self._end("timeout", "time limit reached")
        elif kind == LOOK:
            terminated = not self._look()
        else:
            self._platform.wait(duration)
        self._steps += 1
        if not (terminated or truncated) and self._steps >= self.max_steps:
            truncated = True
            self._end("timeout", f"{self.max_steps} steps (max_steps)")
        w = self.reward_weights
        reward = w.progress * (d_before - self._distance()) - w.time * (self._platform.time - t_before)
        if self._outcome == "reached_goal":
            reward += w.goal
        elif self._outcome == "collision":
            reward -= w.collision
        return self._observation(), float(reward), bool(terminated), bool(truncated), self._info()

    def render(self):
        """The camera's view from the robot's true pose now, RGB (H x W x 3 uint8)."""
        if self.render_mode != "rgb_array" or self._platform is None:
            return None
        if self._viewer is None:
            self._viewer = Renderer(self.camera, self.config.render)
        return self._viewer.render(self.world, self._platform.pose, self._platform.time)[:, :, ::-1].copy()

    def close(self):
        """Ends the episode and the runs of the policies attached (PilotPolicy); may be called twice."""
        self._end_policies()
        self._platform = None
        self._viewer = None

    # ------------------------------------------------------------------ platform
    @property
    def platform(self):
        """The SimulatedPlatform of the episode (None before reset and after close)."""
        return self._platform

    def attach(self, policy) -> None:
        """Attaches a policy whose run ``close()`` ends at reset() and close()."""
        self._policies.add(policy)

    def _end_policies(self) -> None:
        for p in list(self._policies):
            p.close()

    def _parse(self, action):
        if self.step_mode == "sampling":
            return DRIVE, self._motion(action), self.config.loop.dt
        if not isinstance(action, dict) or not {"kind", "action", "duration"} <= set(action):
            raise ConfigError(
                f"action: step_mode 'platform' takes a dict with 'kind', 'action' and 'duration', got {action!r}"
            )
        kind = action["kind"]
        kind = _KINDS.get(kind, kind) if isinstance(kind, str) else kind
        if not (isinstance(kind, (int, np.integer)) and int(kind) in (DRIVE, LOOK, WAIT)):
            raise ConfigError(
                f"action.kind: expected 0 (drive), 1 (look) or 2 (wait), got {action['kind']!r}"
            )
        duration = np.asarray(action["duration"], dtype=np.float64).reshape(-1)
        if duration.size != 1 or not (math.isfinite(duration[0]) and duration[0] >= 0.0):
            raise ConfigError(
                f"action.duration: must be one finite number >= 0 [s], got {action['duration']!r}"
            )
        motion = self._motion(action["action"]) if int(kind) == DRIVE else None
        return int(kind), motion, float(duration[0])

    def _motion(self, action) -> np.ndarray:
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.size != 2 or not np.all(np.isfinite(a)):
            raise ConfigError(f"action: expected two finite numbers [m/s], got {action!r}")
        if self.step_mode == "sampling":  # the wheels' limit (a platform step is the raw call)
            a = np.clip(a, self.action_space.low, self.action_space.high)
        return a

    def _wheels(self, motion: np.ndarray) -> WheelSpeeds:
        if self.action_kind == "wheels":
            left, right = float(motion[0]), float(motion[1])
            return WheelSpeeds(left=left, right=right, action=WheelAction.stop)
        sh = speed_heading(float(motion[0]), float(motion[1]))  # eq. (24)
        known = self._odometry.pose if self.config.loop.feedback.name == "odometry" else self._platform.pose
        return wheel_speeds(sh.speed, wrap_angle(sh.heading - known.phi), self.config.wheels)  # Algorithm 3

    def _drive(self, motion, duration: float) -> bool:
        d = self._platform.drive(self._wheels(motion), duration)
        self._dp = (d.dp_left, d.dp_right)
        if not d.ok:
            self._call_ok = False
            self._end(d.outcome.name, d.message)
            return False
        self._odometry.update(d.dp_left, d.dp_right)  # eq. (25)
        return True

    def _look(self) -> bool:
        frame, outcome, message = self._platform.capture()
        if frame is None:
            self._call_ok = False
            self._end(outcome.name, message)
            return False
        self._image = frame
        if "binary" in self.observe:
            try:
                if not self._free_side_fixed:  # FreeSide.floor: the first frame decides, as in the loop
                    side = self._pipeline.run_stages(frame)["free_side"]
                    self._pipeline = Pipeline(self.config.pipeline.replace(free_side=side))
                    self._free_side_fixed = True
                self._binary = self._pipeline.run(frame)
            except ConfigError:  # an image Algorithm 2 refuses (one class only): no free floor seen
                self._binary = np.zeros(frame.shape[:2], np.uint8)
        return True

    def _end(self, outcome: str, message: str) -> None:
        if self._outcome is None:
            self._outcome = outcome
            self._message = message

    def _distance(self) -> float:
        p = self._platform.pose
        return math.hypot(p.x - self.world.goal[0], p.y - self.world.goal[1])

    def _observation(self):
        if self._single:
            return self._image.copy()
        obs = {}
        if "image" in self.observe:
            obs["image"] = self._image.copy()
        if "binary" in self.observe:
            obs["binary"] = self._binary.copy()
        if "pose" in self.observe:
            p = self._odometry.pose
            obs["pose"] = np.clip(
                np.array([p.x, p.y, wrap_angle(p.phi)]),
                self.observation_space["pose"].low,
                self.observation_space["pose"].high,
            )
        return obs

    def _info(self) -> dict:
        p = self._platform.pose
        return {
            "time": self._platform.time,
            "pose": np.array([p.x, p.y, p.phi]),
            "clearance": self._platform.clearance,
            "min_clearance": self._platform.min_clearance,
            "distance_to_goal": self._distance(),
            "path_length": self._platform.path_length,
            "collided_with": self._platform.collided_with,
            "dp": np.array(self._dp),
            "platform_ok": self._call_ok,
            "outcome": self._outcome,
            "message": self._message,
            "world": self.world.name,
            "steps": self._steps,
        }
