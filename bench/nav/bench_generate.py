"""How long generating the world families takes, and a digest of what was generated.

Usage: python bench/nav/bench_generate.py [--seed 777] [--count 48] [--barn 30]

Generates ``--count`` worlds (the families in turn, robot width 0.43 m; each checked passable by
``check_passage``, the most of the time), then runs ``check_passage`` on every tenth BARN scene up to
``--barn`` of them. Prints the CPU time of each part and a digest of the worlds' files and of the
checks' answers: two builds that print the same digests generated the same worlds.
"""

from __future__ import annotations

import argparse
import hashlib
import time

from harmonav import nav
from harmonav.nav.families import FAMILIES, check_passage, generate_world


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=777)
    ap.add_argument("--count", type=int, default=48)
    ap.add_argument("--barn", type=int, default=30)
    a = ap.parse_args()
    digest = hashlib.sha256()
    t0 = time.process_time()
    for i in range(a.count):
        g = generate_world(FAMILIES[i % len(FAMILIES)], a.seed, i, robot_width=0.43)
        digest.update(nav.world_to_json(g.world).encode())
        digest.update(repr(g.attempts).encode())
    generated = time.process_time() - t0
    checks = hashlib.sha256()
    t0 = time.process_time()
    for i in range(a.barn):
        c = check_passage(nav.barn_world(10 * i), 0.215)
        checks.update(repr((c.passable, c.length, c.narrowest)).encode())
    checked = time.process_time() - t0
    print(f"{a.count} worlds of seed {a.seed}: {generated:.2f} s CPU, digest {digest.hexdigest()[:16]}")
    print(f"check_passage on {a.barn} BARN scenes: {checked:.2f} s CPU, digest {checks.hexdigest()[:16]}")


if __name__ == "__main__":
    main()
