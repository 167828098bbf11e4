"""The on-robot loop's time from frame to wheel command, at 640x480 and 320x240.

harmonav-navigate runs against the firmware-in-the-loop bench (harmonav-fil)
with replayed frames of a corridor; each look's latency is the time from the
frame being read to the first wheel command sent after it (pipeline, floor map,
planner, references, both controllers, Algorithm 3, SET_SPEED and its reply).

Usage: python bench/robot/bench_on_robot_loop.py [--looks N] [--bin DIR]
(--bin: take harmonav-navigate and harmonav-fil from DIR first, e.g. an earlier build's.)
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sysconfig
import tempfile

import cv2
import numpy as np

from harmonav import nav, sim

WORLD = {
    "format": "harmonav.world",
    "version": 1,
    "name": "corridor",
    "start": [0.0, 0.0, 0.0],
    "goal": [20.0, 0.0],
    "walls": [[-0.5, -1.0, 25.0, -1.0], [-0.5, 1.0, 25.0, 1.0]],
    "obstacles": [
        {"shape": "cylinder", "position": [1.5 + 1.1 * k, 0.5 * (-1) ** k], "radius": 0.12, "height": 0.5}
        for k in range(15)
    ],
}


BIN: list[str] = []


def app(name: str) -> str:
    return shutil.which(
        name, path=os.pathsep.join([*BIN, sysconfig.get_path("scripts"), os.environ.get("PATH", "")])
    )


def measure(width: int, height: int, looks: int, folder: str) -> np.ndarray:
    camera = nav.default_camera(width=width, height=height)
    camera.save(os.path.join(folder, "camera.json"))
    frames = os.path.join(folder, f"frames_{width}")
    os.makedirs(frames, exist_ok=True)
    world = nav.world_from_json(json.dumps(WORLD))
    renderer = nav.Renderer(camera)
    for i, x in enumerate(np.linspace(0.0, 12.0, looks)):
        cv2.imwrite(os.path.join(frames, f"f_{i:04d}.png"), renderer.render(world, sim.Pose(x=float(x)), 0.0))
    nav.default_controllers().save(os.path.join(folder, "pair.json"))
    fil = subprocess.Popen(
        [app("harmonav-fil"), "--stay", "--speedup", "1"], stdout=subprocess.PIPE, text=True
    )
    pty = fil.stdout.readline().strip()
    log = os.path.join(folder, f"cycles_{width}.csv")
    try:
        subprocess.run(
            [app("harmonav-navigate"), "--port", pty, "--source", frames, "--camera",
             os.path.join(folder, "camera.json"), "--controllers", os.path.join(folder, "pair.json"),
             "--goal", "20,0", "--fraction", "0.02", "--time-limit", "600", "--log", log, "--quiet"],
            check=False, timeout=900,
        )  # fmt: skip
    finally:
        fil.kill()
        fil.wait()
    with open(log) as f:
        lat = [float(r["latency"]) for r in csv.DictReader(f) if float(r["latency"]) >= 0]
    return np.array(lat) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--looks", type=int, default=120)
    ap.add_argument("--bin", help="a folder to take harmonav-navigate and harmonav-fil from first")
    args = ap.parse_args()
    if args.bin:
        BIN.append(os.path.abspath(args.bin))
    print("harmonav-navigate:", app("harmonav-navigate"))
    with tempfile.TemporaryDirectory() as folder:
        print(
            f"{'frame':10s} {'looks':>6s} {'median':>10s} {'p99':>10s} {'max':>10s}  (frame -> wheel command)"
        )
        for w, h in ((640, 480), (320, 240)):
            ms = measure(w, h, args.looks, folder)
            p99 = np.percentile(ms, 99) if len(ms) else math.nan
            print(f"{w}x{h:<6d} {len(ms):6d} {np.median(ms):8.2f} ms {p99:8.2f} ms {ms.max():8.2f} ms")


if __name__ == "__main__":
    main()
