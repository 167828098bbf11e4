"""Whether two output folders of ``harmonav bench barn|worlds`` or ``harmonav reproduce`` hold the
same results, the compute-time fields left out (``compute_s``, ``seconds``, ``wall_s``,
``real_time_factor_per_job``, any ``*_seconds``).

Compares every .csv, .json, .jsonl and .md file of the first folder with the same file of the
second (JSON Lines records in any order); exits 1 when any differs or is missing.

Usage: python bench/nav/compare_outputs.py BEFORE AFTER
"""

from __future__ import annotations

import csv
import json
import os
import sys

TIMING = {"compute_s", "seconds", "wall_s", "real_time_factor_per_job", "compute_seconds"}


def strip(value):
    """The value with every compute-time field left out (recursively)."""
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if k not in TIMING and not k.endswith("_seconds")}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def load(path: str):
    if path.endswith(".csv"):
        with open(path, newline="") as f:
            return [strip(row) for row in csv.DictReader(f)]
    if path.endswith(".jsonl"):
        with open(path) as f:
            return sorted((strip(json.loads(line)) for line in f if line.strip()), key=json.dumps)
    if path.endswith(".json"):
        with open(path) as f:
            return strip(json.load(f))
    with open(path) as f:
        return f.read()


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    before, after = sys.argv[1:]
    same_all = True
    for name in sorted(os.listdir(before)):
        if not name.endswith((".csv", ".json", ".jsonl", ".md")):
            continue
        other = os.path.join(after, name)
        if not os.path.exists(other):
            print(f"{name}: missing in {after}")
            same_all = False
            continue
        a, b = load(os.path.join(before, name)), load(other)
        size = f"{len(a)} rows" if isinstance(a, list) else "file"
        same = a == b
        same_all = same_all and same
        print(f"{name}: {size}, {'identical' if same else 'DIFFERENT'} (compute time left out)")
    print("all identical" if same_all else "SOME DIFFER")
    return 0 if same_all else 1


if __name__ == "__main__":
    sys.exit(main())
