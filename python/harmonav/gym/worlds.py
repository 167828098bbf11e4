"""Where the environment's worlds come from: a folder, files, the packaged example worlds,
the 300 BARN scenes, a generator, or any mix of them (:func:`world_source`)."""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterable
from pathlib import Path

import numpy as np

from .. import ConfigError
from ..nav import World, barn_paths, data_dir, example_worlds, load_world

__all__ = ["GENERATED", "WorldSource", "world_source"]

#: The generated kinds of ``worlds=``: rooms like the paper's environments (walls, 3 to 6
#: boxes and cylinders, any start heading) and obstacle fields like BARN's, both from
#: :func:`harmonav.nav.references.generate_world` seeded by the episode's generator.
GENERATED = ("rooms", "fields")


class WorldSource:
    """Picks each episode's world with the episode's random generator.

    A list of worlds (files, loaded when picked; or World objects) is drawn from
    uniformly; a generator ``f(rng) -> World`` is called with the generator.
    """

    def __init__(self, entries: list, generators: list[Callable], name: str):
        self._entries = entries
        self._generators = generators
        self.name = name
        if not entries and not generators:
            raise ConfigError(f"worlds: no worlds in {name}")

    def __len__(self) -> int:
        """The number of listed worlds (generators not counted)."""
        return len(self._entries)

    @property
    def generated(self) -> bool:
        """Whether some worlds come from a generator."""
        return bool(self._generators)

    def pick(self, rng: np.random.Generator) -> World:
        """A world drawn with `rng` (listed worlds and generators equally likely, per item)."""
        k = int(rng.integers(len(self._entries) + len(self._generators)))
        if k < len(self._entries):
            return self.get(k)
        world = self._generators[k - len(self._entries)](rng)
        if not isinstance(world, World):
            raise ConfigError(
                f"worlds: a generator returned {type(world).__name__}, not a harmonav.nav.World"
            )
        return world

    def get(self, index: int) -> World:
        """Listed world number `index`."""
        if not 0 <= index < len(self._entries):
            raise ConfigError(f"world: index {index} is not in [0, {len(self._entries)})")
        e = self._entries[index]
        return e if isinstance(e, World) else load_world(str(e))

    def __repr__(self) -> str:
        gen = f", {len(self._generators)} generator(s)" if self._generators else ""
        return f"WorldSource({self.name!r}, {len(self._entries)} worlds{gen})"


def _generated(kind: str) -> Callable[[np.random.Generator], World]:
    from ..nav.references import generate_world

    def make(rng: np.random.Generator) -> World:
        seed = int(rng.integers(2**31 - 1))
        if kind == "rooms":
            heading = float(rng.uniform(-math.pi, math.pi))
            return generate_world(seed, heading=heading, name=f"room_{seed}")
        return generate_world(seed, kind="field", obstacles=(15, 30), name=f"field_{seed}")

    return make


def _add(spec, entries: list, generators: list) -> None:
    if isinstance(spec, World):
        entries.append(spec)
    elif callable(spec):
        generators.append(spec)
    elif isinstance(spec, (str, os.PathLike)):
        text = os.fspath(spec)
        if text == "barn":
            entries.extend(barn_paths())
        elif text == "examples":
            entries.extend(data_dir() / "worlds" / f"{n}.json" for n in example_worlds())
        elif text in GENERATED:
            generators.append(_generated(text))
        elif os.path.isdir(text):
            files = sorted(Path(text).glob("*.json"))
            if not files:
                raise ConfigError(f"worlds: no world files (*.json) in the folder '{text}'")
            entries.extend(files)
        elif os.path.isfile(text):
            entries.append(Path(text))
        elif text in example_worlds():
            entries.append(data_dir() / "worlds" / f"{text}.json")
        else:
            raise ConfigError(
                f"worlds: '{text}' is not a folder, a world file, 'barn', 'examples', "
                f"one of {list(GENERATED)} or an example world ({', '.join(example_worlds())})"
            )
    elif isinstance(spec, Iterable):
        for s in spec:
            _add(s, entries, generators)
    else:
        raise ConfigError(f"worlds: cannot take worlds from a {type(spec).__name__}")


def world_source(spec) -> WorldSource:
    """The worlds of ``spec``: ``"barn"`` (the 300 BARN scenes), ``"examples"`` (the packaged
    example worlds), ``"rooms"`` or ``"fields"`` (:data:`GENERATED`), a folder (every ``*.json``
    world file in it, harmonav or BARN format), a world file, an example world's name, a
    :class:`harmonav.nav.World`, a generator ``f(rng: numpy.random.Generator) -> World`` (such
    as a world-family generator), or a list of any of these."""
    if isinstance(spec, WorldSource):
        return spec
    entries: list = []
    generators: list = []
    _add(spec, entries, generators)
    name = (
        spec
        if isinstance(spec, str)
        else f"{len(entries)} worlds" + (" and generators" if generators else "")
    )
    return WorldSource(entries, generators, str(name))
