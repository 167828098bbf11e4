"""Property tests (hypothesis) of the validators: each accepts exactly the values its rule
describes, whatever the value, and refuses the others with a ConfigError naming the field."""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from harmonav import ConfigError, _json, nav, vision
from harmonav.cli import _args
from harmonav.cli.bench import parse_subset

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
BIG_INTS = st.one_of(
    st.integers(), st.integers(-(2**70), 2**70), st.sampled_from([2**32, 2**32 + 1, 2**63, 2**64])
)


def _accepts(fn) -> bool:
    try:
        fn()
        return True
    except ConfigError:
        return False


@SETTINGS
@given(st.integers(-(2**40), 2**40))
def test_kernels_accept_exactly_0_1_and_odd_sizes_up_to_255(k):
    expected = k in (0, 1) or (3 <= k <= 255 and k % 2 == 1)
    img = np.full((9, 9), 100, np.uint8)
    if -(2**31) <= k < 2**31:
        assert _accepts(lambda: vision.PipelineParams(blur_kernel=k)) == expected
        assert _accepts(lambda: vision.PipelineParams(geometric_mean_kernel=k)) == expected
        assert _accepts(lambda: vision.gaussian_blur(img, kernel=k)) == expected
        assert _accepts(lambda: vision.geometric_mean_filter(img, kernel=k)) == expected


@SETTINGS
@given(st.floats(allow_nan=True, allow_infinity=True), st.floats(allow_nan=True, allow_infinity=True))
def test_contrast_accepts_a_finite_positive_gain_and_a_pivot_in_0_255(gain, pivot):
    expected = math.isfinite(gain) and gain > 0 and math.isfinite(pivot) and 0 <= pivot <= 255
    assert _accepts(lambda: vision.contrast_table(gain, pivot)) == expected
    assert _accepts(lambda: vision.PipelineParams(contrast_gain=gain, contrast_pivot=pivot)) == expected


@SETTINGS
@given(st.integers(-10, 20000), st.integers(-10, 20000))
def test_camera_sizes_within_the_image_limits(w, h):
    expected = 2 <= w <= 16384 and 2 <= h <= 16384 and w * h <= 2**26
    assert (
        _accepts(lambda: vision.FloorAngleCamera(vision.FloorAngleParams(width=w, height_px=h))) == expected
    )


@SETTINGS
@given(BIG_INTS)
def test_integers_in_files_are_range_checked_never_wrapped(v):
    cam = json.loads(nav.default_camera().to_json())
    cam["width"] = v
    expected = 2 <= v <= 16384 and v * cam["height"] <= 2**26
    assert _accepts(lambda: vision.camera_from_json(json.dumps(cam))) == expected
    world = {"format": "harmonav.world", "version": 1, "start": [0, 0], "goal": [1, 1], "sky": [v, 0, 0]}
    assert _accepts(lambda: nav.world_from_json(json.dumps(world))) == (0 <= v <= 255)


@SETTINGS
@given(st.one_of(BIG_INTS, st.floats(), st.booleans(), st.text(max_size=5), st.none()))
def test_require_int(v):
    expected = not isinstance(v, bool) and (
        (isinstance(v, int) and 0 <= v <= 1000)
        or (isinstance(v, float) and v.is_integer() and 0 <= v <= 1000)
    )
    assert _accepts(lambda: _json.require_int(v, "n", 0, 1000)) == expected


@SETTINGS
@given(st.integers(1, 200))
def test_depth_limit_is_exact(depth):
    text = "[" * depth + "]" * depth
    assert _accepts(lambda: _json.loads(text)) == (depth <= _json.JSON_MAX_DEPTH)
    world = '{"start": [0, 0], "goal": [1, 1], "name": ' + text + "}"  # the world is one level more
    try:
        nav.world_from_json(world)
    except ConfigError as exc:  # refused either way (a name is a string), for the right reason
        assert ("nested deeper" in str(exc)) == (depth + 1 > _json.JSON_MAX_DEPTH), str(exc)


@SETTINGS
@given(st.text(alphabet="0123456789-,x ", max_size=12))
def test_world_subsets_are_indices_in_range(text):
    try:
        got = parse_subset(text, 300)
    except ConfigError as exc:
        assert exc.field == "worlds"
        return
    assert all(0 <= i < 300 for i in got)


@SETTINGS
@given(BIG_INTS)
def test_seeds_on_the_command_line(v):
    try:
        got = _args.seed(str(v))
        assert got == v and 0 <= v <= 2**64 - 1
    except argparse.ArgumentTypeError:
        assert not 0 <= v <= 2**64 - 1
