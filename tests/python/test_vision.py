"""harmonav.vision: Algorithm 2 against OpenCV, cameras, calibration, the image-plane planner."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

import harmonav
from harmonav import nav, vision
from harmonav.sim import Pose

RNG = np.random.default_rng(4)


def scene(h=120, w=160, channels=3):
    img = RNG.integers(140, 220, size=(h, w, channels), dtype=np.uint8)
    r0, r1, c0, c1 = h // 4, 2 * h // 3, w // 3, 3 * w // 5
    img[r0:r1, c0:c1] = RNG.integers(10, 90, size=(r1 - r0, c1 - c0, channels), dtype=np.uint8)
    return img if channels == 3 else img[:, :, 0].copy()


def test_grey_blur_contrast_threshold_are_bit_exact_with_opencv():
    img = scene()
    grey = vision.to_grey(img)
    np.testing.assert_array_equal(grey, cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))
    blurred = vision.gaussian_blur(grey, 5, 0.0)
    np.testing.assert_array_equal(
        blurred, cv2.GaussianBlur(grey, (5, 5), 0.0, borderType=cv2.BORDER_REFLECT_101)
    )
    table = np.clip(np.floor(128.0 + 1.5 * (np.arange(256) - 128.0) + 0.5), 0, 255).astype(np.uint8)
    np.testing.assert_array_equal(vision.contrast_table(1.5, 128.0), table)
    np.testing.assert_array_equal(
        vision.adjust_contrast(blurred, vision.ContrastMethod.linear, 1.5, 128.0), cv2.LUT(blurred, table)
    )
    np.testing.assert_array_equal(
        vision.adjust_contrast(blurred, vision.ContrastMethod.equalize), cv2.equalizeHist(blurred)
    )
    binary, t, single = vision.segment(blurred, vision.PipelineParams())
    t_cv, b_cv = cv2.threshold(blurred, 0, 255, cv2.THRESH_BINARY | cv2.THRESH_OTSU)
    assert t == t_cv and not single
    np.testing.assert_array_equal(binary, b_cv)
    p = vision.PipelineParams(
        threshold=vision.ThresholdMethod.adaptive_gaussian, adaptive_block=31, adaptive_offset=-5.0
    )
    binary, _, _ = vision.segment(blurred, p)
    np.testing.assert_array_equal(
        binary,
        cv2.adaptiveThreshold(blurred, 255, cv2.ADAPTIVE_THRESH_GAUSSIAN_C, cv2.THRESH_BINARY, 31, -5.0),
    )
    p = vision.PipelineParams(
        threshold=vision.ThresholdMethod.fixed, fixed_threshold=120, free_side=vision.FreeSide.dark
    )
    binary, _, _ = vision.segment(blurred, p)
    np.testing.assert_array_equal(binary, cv2.threshold(blurred, 120, 255, cv2.THRESH_BINARY_INV)[1])


def geometric_mean_numpy(grey, k=3):
    """The geometric-mean stage computed independently: exp of the window mean of log(1 + I), minus 1,
    borders reflected (OpenCV's BORDER_REFLECT_101 is numpy's "reflect")."""
    r = k // 2
    logs = np.log1p(np.pad(grey.astype(np.float64), r, mode="reflect"))
    windows = (
        sum(logs[i : i + grey.shape[0], j : j + grey.shape[1]] for i in range(k) for j in range(k)) / k**2
    )
    return np.clip(np.rint(np.exp(windows) - 1.0), 0, 255).astype(np.uint8)


def assert_close_to_geometric_mean(out, grey, k=3):
    diff = np.abs(out.astype(int) - geometric_mean_numpy(grey, k).astype(int))
    assert diff.max() <= 1  # the filter's rounding of log and exp tables
    assert np.mean(diff == 0) > 0.99


def test_geometric_mean_filter_against_numpy():
    grey = scene(channels=1)
    grey[10, 10] = 0
    assert_close_to_geometric_mean(vision.geometric_mean_filter(grey, 3), grey, 3)
    assert_close_to_geometric_mean(vision.geometric_mean_filter(grey, 5), grey, 5)


def test_the_pipeline_is_the_stages_in_a_row_and_matches_opencv_python():
    img = scene()
    params = vision.PipelineParams()
    stages = vision.Pipeline(params).run_stages(img)
    grey = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    blurred = cv2.GaussianBlur(grey, (5, 5), 0)
    contrast = cv2.LUT(blurred, vision.contrast_table(params.contrast_gain, params.contrast_pivot))
    np.testing.assert_array_equal(stages["grey"], grey)
    np.testing.assert_array_equal(stages["blurred"], blurred)
    np.testing.assert_array_equal(stages["contrast"], contrast)
    assert_close_to_geometric_mean(stages["geometric_mean"], contrast, params.geometric_mean_kernel)
    _, expect = cv2.threshold(stages["geometric_mean"], 0, 255, cv2.THRESH_BINARY | cv2.THRESH_OTSU)
    np.testing.assert_array_equal(stages["binary"], expect)
    np.testing.assert_array_equal(vision.Pipeline(params).run(img), expect)
    # grey input and any size
    assert vision.Pipeline().run(scene(37, 53, channels=1)).shape == (37, 53)


@pytest.mark.parametrize(
    "bad, word",
    [
        (np.zeros((10, 10), np.float32), "uint8"),
        (np.zeros((10, 10, 4), np.uint8), "channels"),
        (np.zeros((0, 10), np.uint8), "empty"),
        (np.zeros((10,), np.uint8), "dimensions"),
        (np.zeros((10, 10, 3), np.uint8)[:, ::2], "contiguous"),
        (np.zeros((10, 10), np.int16), "uint8"),
    ],
)
def test_bad_images_get_a_clear_error(bad, word):
    with pytest.raises(harmonav.ConfigError, match=word):
        vision.Pipeline().run(bad)


def test_bad_parameters_name_the_field():
    with pytest.raises(harmonav.ConfigError, match="blur_kernel"):
        vision.PipelineParams(blur_kernel=4)
    with pytest.raises(harmonav.ConfigError, match="contrast_gain"):
        vision.PipelineParams(contrast_gain=math.nan)
    with pytest.raises(TypeError, match="blur"):
        vision.PipelineParams(blurr_kernel=3)


def test_camera_round_trips():
    cams = [
        vision.FloorAngleCamera(vision.FloorAngleParams(width=200, height_px=150)),
        vision.PinholeCamera(
            vision.PinholeParams.from_fov(
                width=320, height=240, horizontal_fov=1.6, camera_height=0.4, tilt=0.5
            )
        ),
        vision.PinholeCamera(vision.PinholeParams(k1=-0.2, k2=0.05, p1=1e-3, p2=-1e-3, tilt=0.6)),
    ]
    for cam in cams:
        uu, vv = np.meshgrid(np.linspace(0, cam.width - 1, 23), np.linspace(0, cam.height - 1, 19))
        px = np.column_stack([uu.ravel(), vv.ravel()])
        floor = cam.image_to_floor_many(px)
        ok = np.isfinite(floor[:, 0])
        assert ok.sum() > 100
        back = cam.image_to_floor_many(cam.floor_to_image_many(floor[ok]))
        assert np.max(np.abs(back - floor[ok])) < 1e-9
        np.testing.assert_allclose(cam.floor_to_image_many(floor[ok]), px[ok], atol=1e-6)
        again = vision.camera_from_json(cam.to_json())
        assert again.to_json() == cam.to_json()


def test_renderer_and_conversion_agree():
    cam = nav.default_camera()
    world = nav.World(start=Pose(x=0.0, y=0.0, phi=0.0), goal=np.array([5.0, 0.0]))
    world.floor = nav.FloorStyle(noise=0.0, tile=0.3)
    pose = Pose(x=0.5, y=-1.0, phi=0.7)
    frame = nav.Renderer(cam).render(world, pose, 0.0)
    c, s = math.cos(pose.phi), math.sin(pose.phi)
    for u, v in [(10, 200), (160, 150), (300, 230), (77, 120)]:
        fx, fy = cam.image_to_floor(u, v)
        wx, wy = pose.x + fx * s + fy * c, pose.y - fx * c + fy * s
        assert tuple(frame[v, u]) == tuple(nav.Renderer.floor_colour(world.floor, wx, wy))
        # a floor point projected into the image lands on the same pixel
        pu, pv = cam.floor_to_image(fx, fy)
        assert abs(pu - u) < 1e-6 and abs(pv - v) < 1e-6


def _board_image(camera_matrix, rvec, tvec, size, pattern, square):
    cols, rows = pattern[0] + 1, pattern[1] + 1
    w, h = size
    corners = np.array(
        [[0, 0, 0], [cols * square, 0, 0], [cols * square, rows * square, 0], [0, rows * square, 0]], float
    )
    img_pts, _ = cv2.projectPoints(corners - [square, square, 0], rvec, tvec, camera_matrix, None)
    board = np.kron((np.indices((rows, cols)).sum(axis=0) % 2) * 255, np.ones((40, 40))).astype(np.uint8)
    src = np.array([[0, 0], [cols * 40, 0], [cols * 40, rows * 40], [0, rows * 40]], np.float32)
    H = cv2.getPerspectiveTransform(src, img_pts.reshape(4, 2).astype(np.float32))
    return cv2.warpPerspective(board, H, (w, h), borderValue=128)


def test_checkerboard_calibration_recovers_the_intrinsics(tmp_path):
    K = np.array([[300.0, 0, 159.5], [0, 300.0, 119.5], [0, 0, 1]])
    pattern, square = (7, 5), 0.03
    images = []
    for k in range(8):
        rvec = np.array([0.25 * math.sin(k), 0.3 * math.cos(1.3 * k), 0.1 * k - 0.3])
        tvec = np.array([-0.1 + 0.01 * k, -0.08, 0.5 + 0.03 * k])
        images.append(_board_image(K, rvec, tvec, (320, 240), pattern, square))
    out = tmp_path / "camera.json"
    cal = vision.calibrate_pinhole(
        images, pattern=pattern, square=square, camera_height=0.4, tilt=0.5, output=out
    )
    assert cal.images_used >= 6
    assert abs(cal.camera.params.fx - 300) < 6 and abs(cal.camera.params.fy - 300) < 6
    assert abs(cal.camera.params.cx - 159.5) < 6
    loaded = vision.load_camera(str(out))
    assert abs(loaded.params.fx - cal.camera.params.fx) < 1e-9
    with pytest.raises(harmonav.ConfigError, match="at least 3"):
        vision.calibrate_pinhole([np.full((240, 320), 128, np.uint8)] * 3, camera_height=0.4, tilt=0.5)


# ---------------------------------------------------------------- planner properties on rendered views


def _view(world, pose=None):
    cam = nav.default_camera()
    frame = nav.Renderer(cam).render(world, pose or world.start, 0.0)
    return cam, vision.Pipeline().run(frame)


def _world(obstacles):
    w = nav.World(start=Pose(x=0.0, y=0.0, phi=math.pi / 2), goal=np.array([0.0, 8.0]))
    w.obstacles = obstacles
    return w


def _cyl(x, y, r):
    return nav.Obstacle(shape=nav.Shape.cylinder, position=np.array([x, y]), radius=r, colour=[40, 40, 160])


def test_path_stays_on_free_pixels_with_the_clearance_and_is_continuous():
    world = _world([_cyl(0.1, 1.4, 0.25), _cyl(-0.9, 2.2, 0.2), _cyl(0.9, 2.6, 0.3)])
    cam, binary = _view(world)
    params = vision.PlannerParams(half_width=0.2)
    path = vision.ImagePlanner(cam, params).plan(binary, np.array([0.0, 8.0]))
    assert path.status == vision.PlanStatus.ok
    px = path.pixels.astype(int)
    assert np.all(binary[px[:, 1], px[:, 0]] == 255)
    assert np.all(np.abs(np.diff(px, axis=0)) <= 1)  # 8-connected
    # clearance on the floor: the robot's half-width to every obstacle outline (the world's truth)
    for f in path.floor[1:]:
        wx, wy = f[0], f[1]  # robot at the origin facing +y, x to the right: world x = robot x
        assert world.clearance(np.array([wx, wy])) >= params.half_width - 0.03


def test_mirrored_view_gives_the_mirrored_path():
    world = _world([_cyl(0.25, 1.3, 0.2), _cyl(-0.8, 2.4, 0.3)])
    cam, binary = _view(world)
    planner = vision.ImagePlanner(cam, vision.PlannerParams())
    a = planner.plan(binary, np.array([0.3, 8.0]))
    b = planner.plan(np.ascontiguousarray(binary[:, ::-1]), np.array([-0.3, 8.0]))
    assert a and b
    np.testing.assert_allclose(a.waypoints[:, 0], cam.width - 1 - b.waypoints[:, 0], atol=1e-6)
    np.testing.assert_allclose(a.waypoints[:, 1], b.waypoints[:, 1])


def test_reaches_the_top_of_the_free_region_and_says_no_path_on_a_wall():
    cam, binary = _view(_world([]))
    planner = vision.ImagePlanner(cam, vision.PlannerParams())
    path = planner.plan(binary, np.array([0.0, 20.0]))
    free_rows = np.where(binary.min(axis=1) == 255)[0]
    assert path and path.waypoints[-1, 1] <= free_rows.min() + planner.cell_size
    wall = nav.Obstacle(
        shape=nav.Shape.box,
        position=np.array([0.0, 0.6]),
        size=np.array([6.0, 0.1]),
        height=1.5,
        colour=[60, 40, 30],
    )
    cam, binary = _view(_world([wall]))
    blocked = planner.plan(binary, np.array([0.0, 20.0]))
    assert blocked.status == vision.PlanStatus.no_path and not blocked
    with pytest.raises(harmonav.ConfigError, match="binary"):
        planner.plan(np.zeros((10, 10), np.uint8), np.array([0.0, 1.0]))


def test_the_floor_appearance_model_learns_a_patterned_floor_and_tells_hues_apart():
    from harmonav.vision import FloorAppearance, FloorAppearanceParams

    h, w = 120, 160
    img = np.zeros((h, w, 3), np.uint8)
    checker = ((np.arange(h)[:, None] // 10 + np.arange(w)[None, :] // 10) % 2).astype(bool)
    img[checker] = (230, 230, 230)  # white tiles (BGR)
    img[~checker] = (25, 25, 25)  # black tiles
    img[10:50, 30:70] = (40, 40, 200)  # an obstacle: red, as bright as ...
    img[10:50, 90:130] = (200, 60, 60)  # ... and blue
    model = FloorAppearance(FloorAppearanceParams(median_kernel=0))
    assert not model.learned and model.classify(img).max() == 0  # nothing learned: no floor
    x, y, rw, rh = model.region(w, h)
    assert (y + rh, rw) == (h, round(0.6 * w))
    assert FloorAppearance(FloorAppearanceParams(edge_threshold=0)).learn(img) == rw * rh  # every pixel
    assert 0 < model.learn(img) < rw * rh  # the tiles' blurred borders (edges) are not learned
    binary = model.classify(img)
    floor = np.ones((h, w), bool)
    floor[10:50, 30:70] = floor[10:50, 90:130] = False
    inner = np.zeros((h, w), bool)  # away from the blurred edges between tiles and obstacles
    for r in range(0, h, 10):
        for c in range(0, w, 10):
            inner[r + 3 : r + 7, c + 3 : c + 7] = True
    assert (binary[floor & inner] == 255).all()  # both tiles are floor (Algorithm 2 reads black as obstacle)
    assert (binary[~floor & inner] == 0).all()  # the coloured obstacles are not
    # an obstacle coming into the reference region is not learned as floor afterwards
    img2 = img.copy()
    img2[h - 20 :, :] = (40, 40, 200)
    model.learn(img2, only_floor=True)
    assert (model.classify(img2)[h - 15 :, 40:120] == 0).all()
    # an obstacle of the floor's brightness, of another hue
    grey = np.full((h, w, 3), 128, np.uint8)
    grey[20:60, 40:100] = (60, 200, 124)  # green (BGR), (R + G + B) / 3 = 128 as the floor
    model = FloorAppearance(FloorAppearanceParams(median_kernel=0))
    model.learn(grey)
    assert (model.classify(grey)[25:55, 45:95] == 0).all() and (model.classify(grey)[70:] == 255).all()
    with pytest.raises(harmonav.ConfigError, match="min_share"):
        FloorAppearanceParams(min_share=2.0)
    with pytest.raises(harmonav.ConfigError, match="image"):
        model.classify(np.zeros((0, 0), np.uint8))
