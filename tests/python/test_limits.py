"""Resource limits computed before anything is allocated: each refusal names the size
and the limit; and one validation path for the vision stages."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harmonav import ConfigError, fuzzy, nav, presets, sim, vision
from harmonav.control import AdaptiveFuzzyController
from harmonav.sim import Plant, Reference, SimulationOptions


def test_navigation_refuses_a_tiny_dt_before_running():
    pair = nav.default_controllers()
    cfg = nav.default_config(controllers=pair)
    cfg.loop.dt = 1e-9
    with pytest.raises(ConfigError) as err:
        nav.Navigator(nav.example_world("environment_1"), pair, nav.default_camera(), cfg)
    assert err.value.field == "loop.dt" or err.value.field == "dt"
    assert "1e-09" in str(err.value)


def test_navigation_refuses_a_step_log_too_big_naming_its_size():
    with pytest.raises(ConfigError) as err:
        nav.NavParams(dt=1e-3, time_limit=1e4)
    assert err.value.field == "time_limit"
    assert "GiB" in str(err.value) and "limit" in str(err.value)


def test_a_pair_whose_metadata_says_dt_1e_9_is_refused():
    pair = nav.default_controllers()
    pair = type(pair)(x=pair.x, y=pair.y, metadata_json='{"sampling_time": 1e-9}')
    with pytest.raises(ConfigError, match="1e-09"):
        cfg = nav.default_config(controllers=pair)
        nav.Navigator(nav.example_world("environment_1"), pair, nav.default_camera(), cfg)


def test_traces_and_reference_tables_are_refused_before_allocation():
    c = presets.axis_controller(mf_count=5)
    # 10^6 rules (1000 MFs on each of e and r_m'): theta's trace is 8 MB a step
    big = AdaptiveFuzzyController(
        fuzzy=fuzzy.TSSystem(inputs=[fuzzy.Partition.uniform(mf_count=1000)] * 2, singletons=np.zeros(10**6)),
        error_dynamics=c.error_dynamics,
        inputs=c.inputs,
    )
    with pytest.raises(ConfigError) as err:
        sim.simulate(
            big,
            Plant.integrator(),
            Reference.sine(amplitude=1, omega=0.1),
            SimulationOptions(t_final=1000.0, dt=1.0, record=True),
        )
    assert err.value.field == "record" and "GiB" in str(err.value) and "limit" in str(err.value)
    assert (
        sim.simulate(
            big,
            Plant.integrator(),
            Reference.sine(amplitude=1, omega=0.1),
            SimulationOptions(t_final=10.0, dt=1.0),
        ).steps
        == 10
    )  # without traces it runs
    # simulate() evaluates the reference as it goes (no table); a table of 10^9 steps is refused
    with pytest.raises(ConfigError) as err:
        sim.make_reference_table(
            c, Reference.sine(amplitude=1, omega=0.1), SimulationOptions(t_final=1e9, dt=1.0)
        )
    assert err.value.field == "t_final" and "reference table" in str(err.value)


def test_mf_and_rule_counts_are_capped_before_building():
    with pytest.raises(ConfigError) as err:
        fuzzy.Partition.uniform(mf_count=2_000_000_000)
    assert err.value.field == "mf_count" and str(fuzzy.MAX_MFS_PER_INPUT) in str(err.value)
    with pytest.raises(ConfigError) as err:
        presets.axis_controller(mf_count=10_000)
    assert err.value.field == "mf_count"
    with pytest.raises(ConfigError) as err:
        fuzzy.TSSystem(inputs=[fuzzy.Partition.uniform(mf_count=1000)] * 3, singletons=np.zeros(1))
    assert err.value.field == "inputs" and str(fuzzy.MAX_RULES) in str(err.value)


@pytest.mark.parametrize("field", ["error_range", "rate_range", "state_range", "pole"])
@pytest.mark.parametrize("value", [0.0, -1.0, math.nan, math.inf])
def test_preset_ranges_must_be_positive(field, value):
    with pytest.raises(ConfigError) as err:
        presets.axis_controller(**{field: value})
    assert err.value.field == field


def test_a_negative_adaptation_gain_is_an_error_not_off():
    with pytest.raises(ConfigError) as err:
        presets.axis_controller(adaptation_gain=-1.0)
    assert err.value.field == "adaptation_gain"
    assert not presets.axis_controller(adaptation_gain=0.0).adaptation.enabled


@pytest.mark.parametrize("width,height", [(100_000, 100_000), (16385, 10), (10_000, 10_000)])
def test_cameras_beyond_the_image_limits_are_refused(width, height):
    with pytest.raises(ConfigError) as err:
        vision.FloorAngleCamera(vision.FloorAngleParams(width=width, height_px=height))
    assert err.value.field in ("width", "height_px")
    assert "limit" in str(err.value) or "must lie in" in str(err.value)


def test_a_huge_image_is_refused_naming_its_size():
    # a 40000 x 40000 view of one byte: refused for its size before anything is allocated
    big = np.lib.stride_tricks.as_strided(np.zeros(1, np.uint8), shape=(40000, 40000), strides=(0, 0))
    for call in (vision.Pipeline().run, vision.to_grey, lambda im: vision.gaussian_blur(im, kernel=3)):
        with pytest.raises(ConfigError) as err:
            call(big)
        assert "40000" in str(err.value) and "limit" in str(err.value)


# ----------------------------------------------------------------- vision stages


@pytest.mark.parametrize("kernel", [2, 4, -3, 256, 100001])
def test_every_stage_refuses_a_bad_kernel(kernel):
    img = np.full((20, 20), 100, np.uint8)
    for call in (
        lambda: vision.geometric_mean_filter(img, kernel=kernel),
        lambda: vision.gaussian_blur(img, kernel=kernel),
        lambda: vision.PipelineParams(blur_kernel=kernel),
        lambda: vision.PipelineParams(geometric_mean_kernel=kernel),
    ):
        with pytest.raises(ConfigError) as err:
            call()
        assert str(kernel) in str(err.value)


@pytest.mark.parametrize("gain", [math.nan, -1.0, 0.0, math.inf])
def test_every_contrast_refuses_a_bad_gain(gain):
    img = np.full((20, 20), 100, np.uint8)
    for call in (
        lambda: vision.adjust_contrast(img, vision.ContrastMethod.linear, gain, 128.0),
        lambda: vision.contrast_table(gain, 128.0),
        lambda: vision.PipelineParams(contrast_gain=gain),
    ):
        with pytest.raises(ConfigError):
            call()


def test_valid_kernels_still_filter():
    img = np.random.default_rng(0).integers(0, 256, (30, 40), dtype=np.uint8)
    out = vision.geometric_mean_filter(img, kernel=3)
    assert out.shape == img.shape and not np.all(out == 255)
    assert np.array_equal(vision.gaussian_blur(img, kernel=1), img)


def test_dt_beyond_t_final_is_refused_not_an_iae_of_zero():
    c = presets.axis_controller(mf_count=5)
    with pytest.raises(ConfigError) as err:
        sim.simulate(
            c,
            Plant.integrator(),
            Reference.sine(amplitude=1, omega=0.1),
            SimulationOptions(t_final=1.0, dt=2.0),
        )
    assert err.value.field == "dt"
    one = sim.simulate(
        c, Plant.integrator(), Reference.sine(amplitude=1, omega=0.1), SimulationOptions(t_final=2.0, dt=2.0)
    )
    assert one.steps == 1 and one.iae > 0


def test_validated_settings_cannot_be_changed_behind_validate_through_a_property():
    # a property used to hand out the object's own settings: n.config.loop.dt = 1e-9 then ran
    # the 16.7 M-step run the constructor refuses, and another thread's run saw it change
    pair = nav.default_controllers()
    n = nav.Navigator(nav.example_world("environment_1"), pair, nav.default_camera(), nav.default_config())
    dt = n.config.loop.dt
    n.config.loop.dt = 1e-9
    n.world.goal = [1e6, 1e6]
    assert n.config.loop.dt == dt and n.world.goal[0] != 1e6
    c = presets.axis_controller(mf_count=5)
    c.adaptation.gain = -1.0
    c.supervisory.v_bar = math.nan
    assert c.adaptation.gain > 0 and math.isfinite(c.supervisory.v_bar)
    p = vision.Pipeline()
    p.params.blur_kernel = 4
    assert p.params.blur_kernel != 4
    cam = nav.default_camera()
    width = cam.params.width
    cam.params.width = 10**6
    assert cam.params.width == width
