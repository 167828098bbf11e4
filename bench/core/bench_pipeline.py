"""Algorithm 2 (the default settings) against the same stages as opencv-python calls, one thread.

Usage: python bench/core/bench_pipeline.py [--frames 300] [--rounds 7]

Frames: rendered views (BARN scene 7 and environment_1) at 640 x 480 and 320 x 240.
Each side is called from Python, timed in alternating rounds (best round each):

- harmonav `vision.Pipeline.run` (C++; a new output array per call);
- the peer at its best-known setting: opencv-python with every output preallocated
  (`dst=`), steps 4 and 5 in one float LUT (ln(1 + contrast(k))), one thread
  (`cv2.setNumThreads(1)`): cvtColor, GaussianBlur 5 x 5, LUT, boxFilter 3 x 3,
  exp, convertScaleAbs (exp(m) - 1 >= 0), threshold with THRESH_OTSU;
- the peer written plainly (new arrays, two LUTs), for reference.

The outputs are compared pixel for pixel and the count of differing pixels printed
(boxFilter sums the 3 x 3 window in its own order, so a float rounding can move a
pixel by one grey level; the threshold hides most of them).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import time
from functools import partial

import cv2
import numpy as np

from harmonav import nav, vision


def rounds_of(fns, repeats: int, rounds: int) -> list[float]:
    """Each function timed in alternating rounds; the best round of each [ms per call]."""
    for fn in fns:
        fn()
    best = [float("inf")] * len(fns)
    for _ in range(rounds):
        for i, fn in enumerate(fns):
            t = time.perf_counter()
            for _ in range(repeats):
                fn()
            best[i] = min(best[i], (time.perf_counter() - t) / repeats * 1e3)
    return best


class BestPeer:
    """The stages as opencv-python calls, outputs preallocated, one LUT for steps 4 and 5."""

    def __init__(self, shape, params: vision.PipelineParams):
        rows, cols = shape[:2]
        table = vision.contrast_table(params.contrast_gain, params.contrast_pivot).reshape(256)
        self.table = np.log1p(table.astype(np.float64)).astype(np.float32).reshape(1, 256)
        self.ksize = (params.blur_kernel, params.blur_kernel)
        self.grey = np.empty((rows, cols), np.uint8)
        self.blurred = np.empty((rows, cols), np.uint8)
        self.logs = np.empty((rows, cols), np.float32)
        self.mean = np.empty((rows, cols), np.float32)
        self.geo = np.empty((rows, cols), np.uint8)
        self.binary = np.empty((rows, cols), np.uint8)

    def __call__(self, frame):
        cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY, dst=self.grey)
        cv2.GaussianBlur(self.grey, self.ksize, 0, dst=self.blurred)
        cv2.LUT(self.blurred, self.table, dst=self.logs)
        cv2.boxFilter(self.logs, cv2.CV_32F, (3, 3), dst=self.mean)
        cv2.exp(self.mean, dst=self.mean)
        cv2.convertScaleAbs(self.mean, dst=self.geo, alpha=1.0, beta=-1.0)
        cv2.threshold(self.geo, 0, 255, cv2.THRESH_BINARY | cv2.THRESH_OTSU, dst=self.binary)
        return self.binary


def plain_peer(params: vision.PipelineParams):
    table = vision.contrast_table(params.contrast_gain, params.contrast_pivot)
    log_table = np.log1p(np.arange(256, dtype=np.float64)).astype(np.float32)
    k = params.blur_kernel

    def run(frame):
        grey = cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
        blurred = cv2.GaussianBlur(grey, (k, k), 0)
        logs = cv2.LUT(cv2.LUT(blurred, table), log_table)
        geo = cv2.convertScaleAbs(cv2.exp(cv2.boxFilter(logs, cv2.CV_32F, (3, 3))), alpha=1.0, beta=-1.0)
        return cv2.threshold(geo, 0, 255, cv2.THRESH_BINARY | cv2.THRESH_OTSU)[1]

    return run


def machine() -> str:
    out = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
    model = next(
        (line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name")), ""
    )
    load = os.getloadavg()[0]
    return (
        f"{os.cpu_count()} cores, {model or platform.processor()}, load {load:.1f}, "
        f"Python {platform.python_version()}, opencv-python {cv2.__version__}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=300, help="calls per round")
    ap.add_argument("--rounds", type=int, default=7)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    vision.set_num_threads(1)
    print(f"machine: {machine()}")
    params = vision.PipelineParams()
    print("| frame | harmonav [ms] | best peer [ms] | ratio | plain peer [ms] | ratio | pixels differing |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for width, height in ((640, 480), (320, 240)):
        cam = nav.default_camera(width=width, height=height)
        renderer = nav.Renderer(cam)
        for name, world in (
            ("barn 7", nav.barn_world(7)),
            ("environment_1", nav.example_world("environment_1")),
        ):
            frame = renderer.render(world, world.start, 0.0)
            pipeline = vision.Pipeline(params)
            best, plain = BestPeer(frame.shape, params), plain_peer(params)
            ours = pipeline.run(frame)
            differ = int(np.count_nonzero(ours != best(frame)))
            assert np.array_equal(best(frame), plain(frame))
            t_ours, t_best, t_plain = rounds_of(
                [partial(pipeline.run, frame), partial(best, frame), partial(plain, frame)],
                args.frames,
                args.rounds,
            )
            print(
                f"| {name}, {width} x {height} | {t_ours:.3f} | {t_best:.3f} | {t_best / t_ours:.2f} "
                f"| {t_plain:.3f} | {t_plain / t_ours:.2f} | {differ} of {ours.size} |"
            )


if __name__ == "__main__":
    main()
