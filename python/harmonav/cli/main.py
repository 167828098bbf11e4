"""Entry point: ``harmonav <command> ...``; each command lives in its own module."""

from __future__ import annotations

import argparse
import sys

from .. import ConfigError, __version__
from . import bench, design, figures, navigate, reproduce, simulate
from . import references as references_command

# Each command module provides add_parser(subparsers) and run(args) -> int.
COMMANDS = [simulate]
COMMANDS += [design, reproduce]
COMMANDS += [references_command]
COMMANDS += [navigate, bench, figures]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="harmonav",
        description="Vision-based robot navigation with harmony-search-designed adaptive fuzzy controllers",
    )
    parser.add_argument("--version", action="version", version=f"harmonav {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in COMMANDS:
        module.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except ConfigError as exc:
        print(f"harmonav {args.command}: {exc}", file=sys.stderr)
        return 2
    except (OSError, ValueError) as exc:
        print(f"harmonav {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
