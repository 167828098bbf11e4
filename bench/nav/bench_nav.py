"""Speed of the vision pipeline, the planner and the simulated navigation.

Usage: python bench/nav/bench_nav.py [--frames 300] [--barn 30]

1. Algorithm 2 on a rendered 640 x 480 frame, one thread: harmonav's C++ pipeline
   against the same stages written as opencv-python calls, in alternating rounds
   (best of seven); then the pipeline plus the image-plane planner.
2. The simulated navigation (rendering, pipeline, planning, control, odometry):
   simulated time per wall-clock second on the two example environments and a
   sample of BARN scenes, one thread.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import time

import cv2
import numpy as np

from harmonav import nav, vision


def timed(fn, repeats: int) -> float:
    """Best of seven rounds of the mean time per call [ms] (the least disturbed round on a shared machine)."""
    fn()
    rounds = []
    for _ in range(7):
        t = time.perf_counter()
        for _ in range(repeats):
            fn()
        rounds.append((time.perf_counter() - t) / repeats * 1e3)
    return min(rounds)


def timed_pair(fa, fb, repeats: int) -> tuple[float, float]:
    """Two functions timed in alternating rounds (best of seven each), so that load changes hit both alike."""
    fa()
    fb()
    ra, rb = [], []
    for _ in range(7):
        for fn, out in ((fa, ra), (fb, rb)):
            t = time.perf_counter()
            for _ in range(repeats):
                fn()
            out.append((time.perf_counter() - t) / repeats * 1e3)
    return min(ra), min(rb)


class OpenCVPythonPipeline:
    """Algorithm 2 as opencv-python calls, at its best: every output preallocated and passed
    as ``dst`` (no allocation per frame), and steps 4 and 5 fused into one table
    ln(1 + contrast(k)) as harmonav's fast path does (one LUT instead of two). What the
    peer's API cannot do: Otsu's threshold without harmonav's single-class rule (the two
    agree on a two-class view like this one)."""

    def __init__(self, frame, contrast_table):
        h, w = frame.shape[:2]
        self.fused = np.log1p(np.asarray(contrast_table, dtype=np.float64)).astype(np.float32).reshape(1, 256)
        self.grey = np.empty((h, w), np.uint8)
        self.blurred = np.empty((h, w), np.uint8)
        self.logs = np.empty((h, w), np.float32)
        self.mean = np.empty((h, w), np.float32)
        self.geo = np.empty((h, w), np.uint8)
        self.binary = np.empty((h, w), np.uint8)

    def __call__(self, frame):
        cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY, dst=self.grey)
        cv2.GaussianBlur(self.grey, (5, 5), 0, dst=self.blurred)
        cv2.LUT(self.blurred, self.fused, dst=self.logs)
        cv2.boxFilter(self.logs, cv2.CV_32F, (3, 3), dst=self.mean)
        cv2.exp(self.mean, dst=self.mean)
        cv2.convertScaleAbs(self.mean, dst=self.geo, alpha=1.0, beta=-1.0)
        cv2.threshold(self.geo, 0, 255, cv2.THRESH_BINARY | cv2.THRESH_OTSU, dst=self.binary)
        return self.binary


def machine() -> str:
    model = ""
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
        model = next(
            (line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name")), ""
        )
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {model or platform.processor()}, Python {platform.python_version()}, OpenCV (Python) {cv2.__version__}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--barn", type=int, default=30, help="BARN scenes in the navigation speed sample")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    vision.set_num_threads(1)
    print(f"machine: {machine()}")

    cam = nav.default_camera(width=640, height=480)
    world = nav.barn_world(7)
    frame = nav.Renderer(cam).render(world, world.start, 0.0)
    params = vision.PipelineParams()
    pipeline = vision.Pipeline(params)
    table = vision.contrast_table(params.contrast_gain, params.contrast_pivot)
    peer = OpenCVPythonPipeline(frame, table)
    planner = vision.ImagePlanner(cam, vision.PlannerParams(half_width=0.215))
    binary = pipeline.run(frame)
    goal = np.array([0.0, 10.0])
    differing = int(np.count_nonzero(peer(frame) != binary))

    t_cpp, t_py = timed_pair(lambda: pipeline.run(frame), lambda: peer(frame), args.frames)
    t_plan = timed(lambda: planner.plan(binary, goal), args.frames)
    t_both = timed(lambda: planner.plan(pipeline.run(frame), goal), args.frames)
    print("\n## Vision on a 640 x 480 frame, one thread")
    print("| what | ms per frame | ratio |")
    print("| --- | --- | --- |")
    print(f"| harmonav Pipeline.run (C++, Algorithm 2; a new output array per call) | {t_cpp:.3f} | 1.00 |")
    print(
        f"| the same stages as opencv-python calls (preallocated outputs, steps 4-5 fused) | {t_py:.3f} | "
        f"{t_py / t_cpp:.2f} |"
    )
    print(f"| ImagePlanner.plan alone | {t_plan:.3f} | |")
    print(f"| pipeline + planner | {t_both:.3f} | |")
    print(
        f"\nbinary images: {differing} of {binary.size} pixels differ "
        f"({'equal pixel for pixel' if differing == 0 else f'{100 * differing / binary.size:.3f} %'})"
    )

    print("\n## Simulated navigation, one thread (rendering, pipeline and planning on every look)")
    print("| world | planner | outcome | simulated s | wall s | x real time |")
    print("| --- | --- | --- | --- | --- | --- |")
    ctl = nav.default_controllers()
    cam320 = nav.default_camera()
    for name in ("environment_1", "environment_2"):
        for planner_kind in ("image", "floor_map"):
            cfg = nav.default_config(robot_width=0.3, planner=planner_kind)
            r = nav.Navigator(nav.example_world(name), ctl, cam320, cfg).run()
            print(
                f"| {name} | {planner_kind} | {r.outcome.name} | {r.time:.1f} | {r.compute_seconds:.3f} | {r.time / r.compute_seconds:.0f} |"
            )
    sim_t = wall_t = 0.0
    for k in np.linspace(0, 299, args.barn).astype(int):
        r = nav.Navigator(nav.barn_world(int(k)), ctl, cam320, nav.barn_config()).run()
        sim_t += r.time
        wall_t += r.compute_seconds
    print(f"| {args.barn} BARN scenes | floor_map | - | {sim_t:.1f} | {wall_t:.3f} | {sim_t / wall_t:.0f} |")


if __name__ == "__main__":
    main()
