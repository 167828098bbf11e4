"""The paper's navigation loop as a policy of the environment (docs/gym.md).

:class:`PilotPolicy` runs the loop of ``Navigator.run`` (the Pilot, unchanged) on a thread of
its own (:class:`harmonav.nav.SteppedPilot`) against a platform whose calls become the
environment's actions: each ``drive`` is a drive step, each ``capture`` a look step (the first
one answered by the reset's frame), each wait a wait step. The environment's answer to each
is what the platform would have said, so the episode is the run of ``harmonav navigate`` on
the same world.
"""

from __future__ import annotations

import contextlib
import threading
import weakref

import gymnasium
import numpy as np

from .. import ConfigError
from ..control import ControllerPair
from ..nav import CallAnswer, NavConfig, Outcome, PlatformCall, SteppedPilot
from ..sim import Pose
from ..vision import CameraModel
from .env import DRIVE, LOOK, WAIT, NavigationEnv

__all__ = ["PilotPolicy"]


def _close(stepped) -> None:
    stepped.close()


class PilotPolicy:
    """The navigation loop with a controller pair as the policy of a
    ``NavigationEnv(step_mode="platform", action="wheels")``.

    Args:
        env: the environment (``gymnasium.make`` wrappers are looked through).
        controllers: the x- and y-direction controllers (a ControllerPair).
        config: the loop's configuration (default: the environment's, which the platform
            uses too; the pair's dt and v_ref come in with
            ``nav.default_config(controllers=pair)`` given to the environment).
        camera: the camera model the loop sees with (default: the environment's).

    Use::

        obs, info = env.reset(seed=s)
        action = policy.reset(obs, info)
        while action is not None:
            obs, reward, terminated, truncated, info = env.step(action)
            action = policy.act(obs, info)  # None: the loop has ended
        result = policy.result()            # the loop's NavResult

    The environment ends the episode where the loop ends its run (the goal, a collision, the
    time limit); after the last step ``act`` returns None. The loop's own ends (no path, a
    stall) end its run with ``act`` returning None while the episode is not over.

    Not for sharing between threads: one episode at a time, from one thread (a second call
    while one is running raises RuntimeError). Ctrl-C during ``act`` ends the run (as
    :meth:`close`) and raises KeyboardInterrupt; ``env.reset()`` and ``env.close()`` end the
    run too.
    """

    def __init__(
        self,
        env: gymnasium.Env,
        controllers: ControllerPair,
        *,
        config: NavConfig | None = None,
        camera: CameraModel | None = None,
    ):
        base = getattr(env, "unwrapped", env)
        if not isinstance(base, NavigationEnv):
            raise ConfigError(f"env: expected a harmonav NavigationEnv, got {type(base).__name__}")
        if base.step_mode != "platform" or base.action_kind != "wheels":
            raise ConfigError(
                "env: PilotPolicy drives the platform call by call: make the environment with "
                f"step_mode='platform' and action='wheels' (got step_mode={base.step_mode!r}, "
                f"action={base.action_kind!r})"
            )
        if base._single is False and "image" not in base.observe:
            raise ConfigError("env: the loop needs the camera image in the observation (observe='image')")
        self._env = base
        self.controllers = controllers
        self.config = base.config if config is None else config
        self.camera = base.camera if camera is None else camera
        self._stepped = None
        self._finalizer = None
        self._call = None
        self._fresh = None  # the reset's frame, for the loop's first capture
        self._result = None
        self._busy = threading.Lock()
        base.attach(self)

    # ------------------------------------------------------------------ episodes
    def reset(self, observation, info):
        """Starts the loop's run on the episode just reset; returns the first action (or None)."""
        with self._exclusive():
            self._close()
            world = self._env.world
            if world is None or info.get("steps", 0) != 0:
                raise ConfigError("info: PilotPolicy.reset takes the observation and info of env.reset()")
            self._stepped = SteppedPilot(
                self.controllers, self.camera, self.config, world, initial=self._answer(info, ok=True)
            )
            self._finalizer = weakref.finalize(self, _close, self._stepped)
            self._fresh = self._image(observation)
            self._result = None
            return self._next()

    def act(self, observation, info):
        """Answers the last action with the step's observation and info; returns the next
        action, or None once the loop's run has ended (then :meth:`result` has it)."""
        with self._exclusive():
            if self._stepped is None:
                raise RuntimeError("PilotPolicy.reset(observation, info) first")
            if self._call is None:
                return None
            call, self._call = self._call, None
            ok = bool(info.get("platform_ok", True))
            frame = self._image(observation) if call.kind == PlatformCall.Kind.capture and ok else None
            self._stepped.answer(self._answer(info, ok=ok, frame=frame))
            return self._next()

    __call__ = act

    def result(self):
        """The loop's NavResult; a run not yet ended is closed first (Outcome.stopped)."""
        with self._exclusive():
            if self._stepped is None:
                raise RuntimeError("no run: PilotPolicy.reset(observation, info) first")
            if not self._stepped.finished:
                self._close()
            if self._result is None:
                self._result = self._stepped.result()
            return self._result

    @property
    def finished(self) -> bool:
        """Whether the loop's run has ended."""
        return self._stepped is not None and self._stepped.finished

    def close(self) -> None:
        """Ends the loop's run (its waiting call fails with Outcome.stopped); the result stays."""
        self._close()

    # ------------------------------------------------------------------ internals
    @contextlib.contextmanager
    def _exclusive(self):
        if not self._busy.acquire(blocking=False):
            raise RuntimeError(
                "PilotPolicy is in use by another call (it is not for sharing between threads)"
            )
        try:
            yield
        finally:
            self._busy.release()

    def _close(self) -> None:
        s = self._stepped
        if s is not None and not s.finished:
            s.close()
            self._result = s.result()
        self._call = None

    def _next(self):
        try:
            while True:
                call = self._stepped.next_call()
                kind = call.kind
                if kind == PlatformCall.Kind.finished:
                    self._result = self._stepped.result()
                    self._call = None
                    return None
                if kind == PlatformCall.Kind.capture and self._fresh is not None:
                    frame, self._fresh = self._fresh, None
                    self._stepped.answer(self._answer(self._env._info(), ok=True, frame=frame))
                    continue
                self._call = call
                if kind == PlatformCall.Kind.drive:
                    w = call.wheels
                    return {
                        "kind": DRIVE,
                        "action": np.array([w.left, w.right]),
                        "duration": np.array([call.duration]),
                    }
                if kind == PlatformCall.Kind.capture:
                    return {"kind": LOOK, "action": np.zeros(2), "duration": np.zeros(1)}
                return {"kind": WAIT, "action": np.zeros(2), "duration": np.array([call.duration])}
        except BaseException:  # Ctrl-C (KeyboardInterrupt) or an error: the run ends cleanly
            self._close()
            raise

    def _image(self, observation):
        return observation if isinstance(observation, np.ndarray) else observation["image"]

    @staticmethod
    def _answer(info, *, ok: bool, frame=None) -> CallAnswer:
        pose = info["pose"]
        outcome = info.get("outcome")
        return CallAnswer(
            ok=ok,
            outcome=Outcome.__members__[outcome] if (not ok and outcome) else Outcome.error,
            message=str(info.get("message", "")) if not ok else "",
            frame=None if frame is None else np.ascontiguousarray(frame),
            dp_left=float(info["dp"][0]),
            dp_right=float(info["dp"][1]),
            clearance=float(info["clearance"]),
            time=float(info["time"]),
            pose=Pose(x=float(pose[0]), y=float(pose[1]), phi=float(pose[2])),
            path_length=float(info["path_length"]),
            min_clearance=float(info["min_clearance"]),
            collided_with=int(info["collided_with"]),
        )
