"""The image pipeline (Algorithm 2), the image-plane planner and the camera models (eq. 20-22).

Also :func:`calibrate_pinhole`, the checkerboard calibration of a pinhole camera
(OpenCV's ``findChessboardCorners`` / ``calibrateCamera``), which writes a camera
file that the C++ side loads with :func:`load_camera`.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from . import ConfigError
from ._core.vision import (
    CameraModel,
    ContrastMethod,
    FloorAngleCamera,
    FloorAngleParams,
    FloorAppearance,
    FloorAppearanceParams,
    FreeSide,
    ImagePath,
    ImagePlanner,
    PinholeCamera,
    PinholeParams,
    Pipeline,
    PipelineParams,
    PipelineStatus,
    PlannerParams,
    PlanStatus,
    ThresholdMethod,
    adjust_contrast,
    camera_from_json,
    contrast_table,
    gaussian_blur,
    geometric_mean_filter,
    get_num_threads,
    load_camera,
    save_camera,
    segment,
    set_num_threads,
    to_grey,
)
from ._files import write_text_atomic

__all__ = [
    "CameraModel",
    "Calibration",
    "ContrastMethod",
    "FloorAngleCamera",
    "FloorAngleParams",
    "FloorAppearance",
    "FloorAppearanceParams",
    "FreeSide",
    "ImagePath",
    "ImagePlanner",
    "PinholeCamera",
    "PinholeParams",
    "Pipeline",
    "PipelineParams",
    "PipelineStatus",
    "PlannerParams",
    "PlanStatus",
    "ThresholdMethod",
    "adjust_contrast",
    "calibrate_pinhole",
    "camera_from_json",
    "contrast_table",
    "gaussian_blur",
    "geometric_mean_filter",
    "get_num_threads",
    "load_camera",
    "save_camera",
    "segment",
    "set_num_threads",
    "to_grey",
]


@dataclass
class Calibration:
    """The result of :func:`calibrate_pinhole`."""

    camera: PinholeCamera
    rms: float  #: reprojection error [px]
    images_used: int
    camera_matrix: np.ndarray
    distortion: np.ndarray


def _as_image(item) -> np.ndarray:
    import cv2

    if isinstance(item, (str, os.PathLike)):
        image = cv2.imread(os.fspath(item), cv2.IMREAD_GRAYSCALE)
        if image is None:
            raise ConfigError(f"images: cannot read '{item}'")
        return image
    image = np.asarray(item)
    if image.dtype != np.uint8 or image.ndim not in (2, 3):
        raise ConfigError(
            f"images: expected 8-bit grey or BGR arrays, got {image.dtype} with shape {image.shape}"
        )
    return cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image


def calibrate_pinhole(
    images: Iterable,
    *,
    pattern: Sequence[int] = (9, 6),
    square: float = 0.025,
    camera_height: float,
    tilt: float,
    floor_image: int | None = None,
    output: str | os.PathLike | None = None,
) -> Calibration:
    """Calibrates a pinhole camera from checkerboard images.

    ``pattern`` is the number of inner corners (columns, rows), ``square`` the
    square size [m]. The mounting (``camera_height`` [m], downward ``tilt``
    [rad]) is given, or, with ``floor_image = k``, measured from image k in
    which the board lies flat on the floor (its pose from the calibration gives
    the camera's height above the board plane and the pitch of the optical axis).
    Writes a "harmonav.camera" file to ``output`` (atomically) when given.
    """
    import cv2

    cols, rows = int(pattern[0]), int(pattern[1])
    if cols < 2 or rows < 2:
        raise ConfigError(f"pattern: expected at least 2 x 2 inner corners, got {tuple(pattern)}")
    if not (square > 0 and math.isfinite(square)):
        raise ConfigError(f"square: must be > 0, got {square}")
    board = np.zeros((rows * cols, 3), np.float32)
    board[:, :2] = np.mgrid[0:cols, 0:rows].T.reshape(-1, 2) * square
    object_points, image_points, size, used = [], [], None, []
    for k, item in enumerate(images):
        grey = _as_image(item)
        if size is None:
            size = grey.shape[::-1]
        elif grey.shape[::-1] != size:
            raise ConfigError(f"images[{k}]: size {grey.shape[::-1]} differs from the first image's {size}")
        found, corners = cv2.findChessboardCorners(grey, (cols, rows))
        if not found:
            continue
        corners = cv2.cornerSubPix(
            grey, corners, (5, 5), (-1, -1), (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 50, 1e-4)
        )
        object_points.append(board)
        image_points.append(corners)
        used.append(k)
    if len(object_points) < 3:
        raise ConfigError(
            f"images: the checkerboard was found in {len(object_points)} images; at least 3 are needed"
        )
    rms, K, dist, rvecs, tvecs = cv2.calibrateCamera(object_points, image_points, size, None, None)
    dist = np.ravel(dist)[:5]
    height, pitch = float(camera_height), float(tilt)
    if floor_image is not None:
        if floor_image not in used:
            raise ConfigError(f"floor_image: the checkerboard was not found in image {floor_image}")
        i = used.index(floor_image)
        R, _ = cv2.Rodrigues(rvecs[i])
        normal_cam = R[:, 2]  # board z axis in the camera frame
        centre_board = -R.T @ tvecs[i].ravel()
        height = abs(float(centre_board[2]))
        # the optical axis (0, 0, 1) against the floor plane: its angle below the plane
        pitch = float(math.asin(abs(normal_cam[2])))
    params = PinholeParams(
        width=int(size[0]),
        height=int(size[1]),
        fx=float(K[0, 0]),
        fy=float(K[1, 1]),
        cx=float(K[0, 2]),
        cy=float(K[1, 2]),
        k1=float(dist[0]),
        k2=float(dist[1]),
        p1=float(dist[2]),
        p2=float(dist[3]),
        k3=float(dist[4]) if dist.size > 4 else 0.0,
        position=np.array([0.0, 0.0, height]),
        tilt=pitch,
    )
    camera = PinholeCamera(params)
    if output is not None:
        text = json.dumps(
            {**json.loads(camera.to_json()), "metadata": {"rms_px": float(rms), "images": len(used)}}
        )
        write_text_atomic(output, text + "\n")
    return Calibration(camera=camera, rms=float(rms), images_used=len(used), camera_matrix=K, distortion=dist)
