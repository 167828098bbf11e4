"""Fuzz target: the vision entry points with random arrays (any shape, dtype and
layout) and random parameters. A call may refuse its arguments only with ConfigError
(or TypeError for an argument of the wrong Python type); it must never crash, hang or
return an image of the wrong shape.

    python tests/fuzz/fuzz_vision.py -max_total_time=60 /tmp/corpus tests/fuzz/corpus/vision
"""

from __future__ import annotations

import sys

import atheris
import numpy as np

with atheris.instrument_imports(include=["harmonav"]):
    from harmonav import ConfigError, nav, vision

_CAMERA = nav.default_camera()
_PLANNER = vision.ImagePlanner(_CAMERA)
_DTYPES = [np.uint8, np.uint8, np.uint8, np.uint16, np.float32, np.int8, np.bool_]


def _image(fdp: atheris.FuzzedDataProvider) -> np.ndarray:
    h = fdp.ConsumeIntInRange(0, 96)
    w = fdp.ConsumeIntInRange(0, 96)
    channels = fdp.PickValueInList([0, 0, 3, 1, 2, 4])
    dtype = fdp.PickValueInList(_DTYPES)
    shape = (h, w) if channels == 0 else (h, w, channels)
    raw = fdp.ConsumeBytes(int(np.prod(shape)) * np.dtype(dtype).itemsize)
    buf = np.frombuffer(raw.ljust(int(np.prod(shape)) * np.dtype(dtype).itemsize, b"\0"), dtype=np.uint8)
    img = buf.view(dtype).reshape(shape) if buf.size else np.zeros(shape, dtype)
    if fdp.ConsumeBool() and img.ndim >= 2 and img.shape[1] > 1:
        img = img[:, ::2]  # not C-contiguous
    return img


def _number(fdp: atheris.FuzzedDataProvider) -> float:
    return fdp.PickValueInList(
        [fdp.ConsumeFloat(), fdp.ConsumeIntInRange(-300, 300), float("nan"), 1e308, -0.0]
    )


def _params(fdp: atheris.FuzzedDataProvider) -> vision.PipelineParams:
    return vision.PipelineParams(
        blur_kernel=fdp.ConsumeIntInRange(-5, 300),
        blur_sigma=_number(fdp),
        contrast=fdp.PickValueInList(list(vision.ContrastMethod.__members__.values())),
        contrast_gain=_number(fdp),
        contrast_pivot=_number(fdp),
        geometric_mean_kernel=fdp.ConsumeIntInRange(-5, 300),
        threshold=fdp.PickValueInList(list(vision.ThresholdMethod.__members__.values())),
        fixed_threshold=_number(fdp),
        adaptive_block=fdp.ConsumeIntInRange(-3, 100),
        free_side=fdp.PickValueInList(list(vision.FreeSide.__members__.values())),
    )


def _shape_ok(out: np.ndarray, img: np.ndarray) -> None:
    assert out.dtype == np.uint8 and out.shape == img.shape[:2], (out.shape, img.shape)


def test_one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    which = fdp.ConsumeIntInRange(0, 7)
    try:
        if which == 0:
            pipeline = vision.Pipeline(_params(fdp))
            img = _image(fdp)
            _shape_ok(pipeline.run(img), img)
        elif which == 1:
            img = _image(fdp)
            _shape_ok(
                vision.gaussian_blur(img, kernel=fdp.ConsumeIntInRange(-10, 400), sigma=_number(fdp)), img
            )
        elif which == 2:
            img = _image(fdp)
            _shape_ok(vision.geometric_mean_filter(img, kernel=fdp.ConsumeIntInRange(-10, 400)), img)
        elif which == 3:
            img = _image(fdp)
            method = fdp.PickValueInList(list(vision.ContrastMethod.__members__.values()))
            _shape_ok(vision.adjust_contrast(img, method, _number(fdp), _number(fdp)), img)
        elif which == 4:
            table = vision.contrast_table(_number(fdp), _number(fdp))
            assert table.shape == (256,)
        elif which == 5:
            img = _image(fdp)
            out, _, _ = vision.segment(img, _params(fdp))
            _shape_ok(out, img)
        elif which == 6:
            img = _image(fdp)
            _shape_ok(vision.to_grey(img), img)
        else:
            binary = np.where(
                np.frombuffer(
                    fdp.ConsumeBytes(_CAMERA.width * _CAMERA.height).ljust(
                        _CAMERA.width * _CAMERA.height, b"\0"
                    ),
                    np.uint8,
                ).reshape(_CAMERA.height, _CAMERA.width)
                > 100,
                255,
                0,
            ).astype(np.uint8)
            if fdp.ConsumeBool():
                binary = _image(fdp)
            _PLANNER.plan(binary, np.array([_number(fdp), _number(fdp)]))
    except ConfigError:
        pass
    except TypeError as exc:
        if "incompatible function arguments" not in str(exc):
            raise


if __name__ == "__main__":
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
