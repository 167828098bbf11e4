"""Entry point: ``harmonav <command> ...``; each command lives in its own module.

Errors reach the user as one line on stderr and an exit status: 2 for a bad argument,
file or setting (and any other error: no traceback is shown; HARMONAV_TRACEBACK=1 shows
it), 130 for Ctrl-C. A command that ran but did not succeed (a navigation that did not
reach the goal, a diverged simulation) returns 1.
"""

from __future__ import annotations

import argparse
import os
import sys

from .. import ConfigError, __version__
from . import bench, design, figures, navigate, reproduce, simulate
from . import references as references_command

# Each command module provides add_parser(subparsers) and run(args) -> int.
COMMANDS = [simulate]
COMMANDS += [design, reproduce]
COMMANDS += [references_command]
COMMANDS += [navigate, bench, figures]

#: exit status of a bad argument, file or setting (argparse's own)
BAD_INPUT = 2
#: exit status after Ctrl-C (128 + SIGINT)
INTERRUPTED = 130


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors: 'harmonav simulate: argument --dt: must be > 0, got -1'."""

    def error(self, message: str):
        self.exit(BAD_INPUT, f"{self.prog}: {one_line(message)} (see {self.prog} --help)\n")


def one_line(text: str) -> str:
    return " ".join(str(text).split())


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="harmonav",
        description="Vision-based robot navigation with harmony-search-designed adaptive fuzzy controllers",
    )
    parser.add_argument("--version", action="version", version=f"harmonav {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for module in COMMANDS:
        module.add_parser(sub)
    return parser


def describe(exc: BaseException) -> str:
    """The one line shown for an error."""
    if isinstance(exc, ConfigError):
        return one_line(exc)
    if isinstance(exc, OSError) and exc.filename is not None:
        return one_line(f"{exc.filename}: {exc.strerror or exc}")
    if isinstance(exc, OSError | ValueError):
        return one_line(exc)
    if isinstance(exc, MemoryError):
        return "out of memory (ask for a smaller problem)"
    return one_line(f"unexpected error: {type(exc).__name__}: {exc} (HARMONAV_TRACEBACK=1 shows where)")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    name = f"harmonav {args.command}"
    try:
        return int(args.run(args) or 0)
    except KeyboardInterrupt:
        print(f"{name}: interrupted", file=sys.stderr)
        return INTERRUPTED
    except Exception as exc:
        if os.environ.get("HARMONAV_TRACEBACK"):
            raise
        print(f"{name}: {describe(exc)}", file=sys.stderr)
        return BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
