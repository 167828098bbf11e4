"""The core through the bindings: fuzzy systems, controllers, simulation, files."""

from __future__ import annotations

import copy
import json
import math
import pickle
import subprocess
import sys

import imageio.v3 as imageio
import jsonschema
import numpy as np
import pytest

import harmonav
from harmonav import ConfigError, presets
from harmonav.control import (
    AdaptationMode,
    AdaptationParams,
    AdaptiveFuzzyController,
    ControllerPair,
    ErrorDynamics,
    SupervisoryParams,
    ideal_control,
)
from harmonav.fuzzy import MembershipFunction, MFType, Partition, TSSystem  # noqa: F401  (used by eval(repr))
from harmonav.sim import Plant, Reference, SimulationOptions, simulate

from golden import load_sim, load_uc

# ---------------------------------------------------------------- construction and repr


def test_constructors_are_keyword_only_with_the_cpp_defaults():
    with pytest.raises(TypeError):
        AdaptationParams(True, 0.1)  # positional arguments are refused
    a = AdaptationParams()
    assert (a.enabled, a.gain, a.mode, a.theta_bound) == (True, 0.01, AdaptationMode.per_step, math.inf)
    s = SupervisoryParams()
    assert (s.enabled, s.v_bar, s.f_upper, s.b_lower) == (True, 1.0, 0.0, 1.0)
    o = SimulationOptions()
    assert (o.t_final, o.dt, o.substeps, o.record) == (100.0, 1.0, 1, False)


def test_parameter_classes_name_a_wrong_type_and_compare_their_arrays():
    from harmonav._core.design import axis_controller
    from harmonav.design import EncodingParams, TrainingPathParams
    from harmonav.sim import CartPole, Duffing, Pose

    for cls, field, value in (
        (AdaptationParams, "gain", "fast"),
        (SupervisoryParams, "v_bar", [1.0]),
        (SimulationOptions, "substeps", "two"),
        (Duffing, "omega", None),
        (CartPole, "pole_mass", "heavy"),
        (Pose, "phi", "north"),
        (EncodingParams, "min_gap", "wide"),
        (TrainingPathParams, "segments", 2.5),
    ):
        with pytest.raises(TypeError, match=rf"^{cls.__name__}\(\): {field} takes (float|int), got "):
            cls(**{field: value})
        with pytest.raises(
            TypeError, match=rf"^{cls.__name__}\(\) got an unexpected keyword argument 'colour'"
        ):
            cls(colour=1)
        assert cls() == cls() and cls(**{field: getattr(cls(), field)}) == cls()
    with pytest.raises(TypeError, match=r"^axis_controller\(\): pole takes float, got 'fast' \(str\)"):
        axis_controller(pole="fast")
    with pytest.raises(ConfigError) as bad:
        axis_controller(mf_count=1)
    assert bad.value.field == "mf_count"
    # q0: an array (the plant's initial state), None for the default; compared by value
    a = SimulationOptions(q0=np.array([1.0, 2.0]))
    assert a == SimulationOptions(q0=np.array([1.0, 2.0]))
    assert a != SimulationOptions(q0=np.array([1.0, 3.0])) and a != SimulationOptions()
    assert SimulationOptions(q0=None) == SimulationOptions() and SimulationOptions(q0=None).q0.size == 0
    a.q0[1] = 5.0  # the attribute is the struct's own array
    np.testing.assert_array_equal(a.q0, [1.0, 5.0])


def test_repr_shows_every_parameter_and_evaluates_back():
    part = Partition.triangular(inner_peaks=[-0.4, 0.1, 0.6], inner_flags=[1.0, 0.3, 0.8])
    assert eval(repr(part)) == part
    system = TSSystem(
        inputs=[
            part,
            Partition.from_functions(functions=[MembershipFunction.gaussian(center=0.0, sigma=0.5)]),
        ],
        singletons=np.linspace(-1, 1, 5),
        input_gains=np.array([0.5, 2.0]),
        output_gain=1.5,
    )
    assert eval(repr(system)) == system
    c = presets.axis_controller(adaptation_gain=0.02, v_bar=0.3)
    text = repr(c)
    for field in (
        "gain=0.02",
        "v_bar=0.3",
        "f_upper=0.0",
        "b_lower=1.0",
        "mode=AdaptationMode.per_step",
        "k=[1.0]",
    ):
        assert field in text
    assert "InputSource(signal=Signal.error, derivative=0)" in text


# ---------------------------------------------------------------- fuzzy systems


def test_partition_flags_and_partition_of_unity():
    p = Partition.triangular(inner_peaks=[-0.5, 0.0, 0.5], inner_flags=[1.0, 0.2, 1.0])
    assert p.active_count == 4 and not p.active(2)
    assert p.support(1) == [-1.0, -0.5, 0.5]
    x = np.linspace(-2, 2, 801)
    total = sum(p.membership(j, x) for j in range(p.size))
    np.testing.assert_allclose(total, 1.0, atol=1e-12)
    np.testing.assert_array_equal(p.membership(2, x), 0.0)


def test_basis_is_a_partition_of_unity_and_evaluate_many_agrees():
    c = presets.axis_controller()
    system = c.fuzzy
    rng = np.random.default_rng(1)
    X = rng.uniform(-2, 2, size=(300, 2))
    u_many = system.evaluate_many(X)
    for x, u in zip(X, u_many, strict=True):
        xi = system.basis(x)
        assert xi.sum() == pytest.approx(1.0, abs=1e-12)
        assert u == pytest.approx(system.singletons @ xi, abs=1e-12)


def test_golden_uc(data_dir):
    c = AdaptiveFuzzyController.load(str(data_dir / "golden_controller.json"))
    rows = load_uc(data_dir)
    u = c.fuzzy.evaluate_many(np.ascontiguousarray(rows[:, :2]))
    np.testing.assert_allclose(u, rows[:, 2], rtol=0, atol=1e-12)


def _evaluate_fis(text: str, x: np.ndarray) -> float:
    """A small independent reader of the exported .fis (trimf, trapmf, gaussmf, sigmf; wtaver)."""
    inputs, outputs, rules, section = [], [], [], None
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("["):
            section = line.strip("[]")
            if section.startswith("Input"):
                inputs.append([])
            continue
        if not line:
            continue
        if section == "Rules":
            ante, rest = line.split(",")
            rules.append(([int(v) for v in ante.split()], int(rest.split("(")[0])))
        elif line.startswith("MF"):
            kind = line.split(":")[1].split(",")[0].strip("'")
            params = [float(v) for v in line.split("[")[1].rstrip("]").split()]
            (inputs[-1] if section.startswith("Input") else outputs).append((kind, params))

    def mu(kind, p, v):
        if kind == "trimf":
            a, b, c = p
            return max(0.0, min((v - a) / (b - a) if b > a else 1.0, (c - v) / (c - b) if c > b else 1.0))
        if kind == "trapmf":
            a, b, c, d = p
            left = 1.0 if v >= b else (v - a) / (b - a)
            right = 1.0 if v <= c else (d - v) / (d - c)
            return max(0.0, min(left, right))
        if kind == "gaussmf":
            s, c = p
            return math.exp(-((v - c) ** 2) / (2 * s * s))
        if kind == "sigmf":
            a, c = p
            return 1.0 / (1.0 + math.exp(-a * (v - c)))
        raise AssertionError(kind)

    num = den = 0.0
    for ante, out in rules:
        w = 1.0
        for i, j in enumerate(ante):
            w *= mu(*inputs[i][j - 1], x[i])
        num += w * outputs[out - 1][1][0]
        den += w
    return num / den


def test_fis_export_reads_back():
    system = TSSystem(
        inputs=[
            Partition.triangular(inner_peaks=[-0.6, 0.1, 0.5], inner_flags=[1, 0, 1]),
            Partition.triangular(inner_peaks=[-0.3, 0.0, 0.7], inner_flags=[0.9, 0.6, 0.1]),
        ],
        singletons=np.sin(np.arange(25.0)),
        input_gains=np.array([0.8, 2.0]),
        output_gain=1.5,
    )
    text = system.to_fis(name="t", input_names=["e", "rdot"])
    assert "Type='sugeno'" in text and "DefuzzMethod='wtaver'" in text and "AndMethod='prod'" in text
    assert text.count("'constant'") == system.active_rule_count == 16
    rng = np.random.default_rng(4)
    for x in rng.uniform(-1.5, 1.5, size=(200, 2)):
        assert _evaluate_fis(text, x) == pytest.approx(system.evaluate(x), abs=1e-9)


# ---------------------------------------------------------------- controller


def test_error_dynamics_and_bad_values():
    d = ErrorDynamics(k=np.array([2.0, 3.0]), Q=np.eye(2))
    assert d.residual() < 1e-9
    np.testing.assert_allclose(d.companion.T @ d.P + d.P @ d.companion, -np.eye(2), atol=1e-12)
    np.testing.assert_array_equal(d.p_n, d.P[:, 1])
    with pytest.raises(ConfigError, match="Hurwitz") as err:
        ErrorDynamics(k=np.array([1.0, -0.5]), Q=np.eye(2))
    assert err.value.field == "k"
    with pytest.raises(ConfigError, match="positive definite"):
        ErrorDynamics(k=np.array([2.0, 3.0]), Q=np.array([[1.0, 2.0], [2.0, 1.0]]))
    with pytest.raises(ValueError):  # ConfigError is a ValueError
        ErrorDynamics(k=np.array([2.0, np.nan]), Q=np.eye(2))


def test_bad_inputs_name_the_field():
    with pytest.raises(ConfigError) as err:
        Partition.triangular(inner_peaks=[0.5, 0.2])
    assert err.value.field == "inner_peaks[1]"
    with pytest.raises(ConfigError, match=r"singletons\[3\]"):
        TSSystem(inputs=[Partition.uniform(mf_count=5)], singletons=np.array([0, 0, 0, np.nan, 0.0]))
    with pytest.raises(ConfigError, match="one singleton per rule"):
        TSSystem(inputs=[Partition.uniform(mf_count=5)], singletons=np.zeros(4))
    with pytest.raises(ConfigError, match="gain"):
        AdaptationParams(gain=float("nan"))
    c = presets.axis_controller()
    with pytest.raises(ConfigError, match="q"):
        c.step(np.zeros(2), np.zeros(2), 1.0)
    with pytest.raises(ConfigError, match="q0"):
        simulate(
            c, Plant.integrator(), Reference.constant(value=0.0), SimulationOptions(q0=np.array([0.0, 1.0]))
        )
    with pytest.raises(ConfigError, match="q0"):
        SimulationOptions(q0=np.array([math.inf]))


def test_step_status_on_nan_and_adaptation_eq9():
    c = presets.axis_controller(adaptation_gain=0.5)
    theta0 = c.theta.copy()
    bad = c.step(np.array([math.nan]), np.array([0.0, 0.0]), 1.0)
    assert not bad.ok and bad.u == 0.0
    np.testing.assert_array_equal(c.theta, theta0)
    s = c.step(np.array([0.1]), np.array([0.4, 0.2]), 0.5)
    xi = c.fuzzy.basis(np.array([0.3, 0.2]))
    np.testing.assert_allclose(c.theta, theta0 + 0.5 * 0.5 * s.ep * xi, atol=1e-15)
    assert s.ep == pytest.approx(0.3 * c.error_dynamics.P[0, 0])
    assert ideal_control(f=0.0, b=1.0, r=np.array([0.4, 0.2]), e=np.array([0.3]), k=np.array([1.0])) == 0.5


# ---------------------------------------------------------------- simulation


@pytest.mark.parametrize("mode", ["per_step", "continuous"])
def test_golden_simulation(data_dir, mode):
    name = "golden_controller.json" if mode == "per_step" else "golden_controller_continuous.json"
    c = AdaptiveFuzzyController.load(str(data_dir / name))
    rows, iae, theta = load_sim(data_dir, mode)
    options = SimulationOptions(
        t_final=20.0, dt=0.5, substeps=1 if mode == "per_step" else 2, record=True, q0=np.array([0.3])
    )
    res = simulate(c, Plant.integrator(), Reference.sine(amplitude=0.8, omega=0.3, offset=0.2), options)
    np.testing.assert_allclose(res.traces.q[:, 0], rows[:, 3], atol=1e-10)
    if mode == "per_step":
        np.testing.assert_allclose(res.traces.u_c, rows[:, 6], atol=1e-10)
        np.testing.assert_allclose(res.traces.u_s, rows[:, 7], atol=1e-10)
        np.testing.assert_allclose(res.traces.v_e, rows[:, 8], atol=1e-10)
    assert res.iae == pytest.approx(iae, abs=1e-10)
    np.testing.assert_allclose(res.theta, theta, atol=1e-10)


def test_traces_are_numpy_views_without_copies():
    c = presets.axis_controller()
    res = simulate(
        c, Plant.integrator(), Reference.sine(amplitude=1, omega=0.1), SimulationOptions(record=True)
    )
    tr = res.traces
    q1, q2 = tr.q, tr.q
    assert not q1.flags.owndata and np.shares_memory(q1, q2)
    assert tr.theta.shape == (101, 25) and tr.r.shape == (101, 2)
    assert res.iae == pytest.approx(np.abs(tr.e).sum() * 1.0)


def test_adaptation_lowers_iae_and_presets_track():
    ref = Reference.sine(amplitude=1.0, omega=0.2)
    o = SimulationOptions(t_final=300.0, dt=0.1)
    c = presets.axis_controller(singletons="zeros", adaptation_gain=1.0, supervisory=False)
    fixed = simulate(c.with_adaptation(AdaptationParams(enabled=False)), Plant.integrator(), ref, o).iae
    adapted = simulate(c, Plant.integrator(), ref, o).iae
    assert adapted < 0.5 * fixed
    # the ideal singletons (u* = r' + k e sampled at the peaks) track a slow sine closely
    ideal = simulate(presets.axis_controller(), Plant.integrator(), ref, o).iae
    assert ideal < 0.2 * adapted


def test_python_callables_as_plant_and_reference():
    c = presets.axis_controller()
    o = SimulationOptions(t_final=50.0, dt=0.5, substeps=2)
    built_in = simulate(c, Plant.integrator(), Reference.sine(amplitude=1, omega=0.3), o)
    plant = Plant.custom(order=1, f=lambda q, t: 0.0, b=lambda q, t: 1.0)
    ref = Reference.function(fn=lambda t, n: [math.sin(0.3 * t), 0.3 * math.cos(0.3 * t)][: n + 1])
    custom = simulate(c, plant, ref, o)
    assert custom.iae == pytest.approx(built_in.iae, rel=1e-12)

    def broken(t, n):
        raise RuntimeError("reference failed")

    with pytest.raises(RuntimeError, match="reference failed"):
        simulate(c, plant, Reference.function(fn=broken), o)


def test_divergence_reports_inf_and_step():
    c = presets.axis_controller(singletons="zeros", adaptation_gain=0.0, supervisory=False)
    res = simulate(
        c,
        Plant.linear(a=np.array([3.0])),
        Reference.constant(value=0.0),
        SimulationOptions(q0=np.array([1.0])),
    )
    assert res.diverged and math.isinf(res.iae) and res.diverged_step == 8


def test_ideal_control_on_wangs_duffing_oscillator():
    # u* of eq. 5 held over each sampling step: the tracking error left is of the order of dt
    k = ErrorDynamics.gains_for_repeated_pole(n=2, pole=2.0)
    errors = []
    for dt in (0.01, 0.005):
        o = SimulationOptions(t_final=30.0, dt=dt, record=True, q0=np.array([2.0, 0.0]))
        res = harmonav.sim.simulate_ideal(Plant.duffing(), k, Reference.sine(amplitude=1.0, omega=1.0), o)
        assert not res.diverged
        errors.append(np.abs(res.traces.e[-int(5 / dt) :]).max())
    assert errors[0] < 0.02
    assert 1.7 < errors[0] / errors[1] < 2.3


# ---------------------------------------------------------------- files


def test_json_round_trip_schema_and_pickle(tmp_path, root_dir, data_dir):
    schema = json.loads((root_dir / "docs" / "controller.schema.json").read_text())
    c = presets.axis_controller(adaptation_gain=0.037)
    c.metadata_json = json.dumps({"seed": 3})
    path = tmp_path / "c.json"
    c.save(str(path))
    back = AdaptiveFuzzyController.load(str(path))
    assert back == c and back.to_json() == c.to_json()
    assert json.loads(back.metadata_json) == {"seed": 3}
    jsonschema.validate(json.loads(path.read_text()), schema)
    jsonschema.validate(json.loads((data_dir / "golden_controller.json").read_text()), schema)
    pair = ControllerPair(x=c, y=presets.axis_controller(adaptation_gain=0.1), metadata_json='{"k": 1}')
    pair.save(str(tmp_path / "pair.json"))
    jsonschema.validate(json.loads((tmp_path / "pair.json").read_text()), schema)
    again = ControllerPair.load(str(tmp_path / "pair.json"))
    assert again.x == pair.x and again.y == pair.y
    assert pickle.loads(pickle.dumps(c)) == c
    assert copy.deepcopy(pair).y == pair.y


def test_bad_files_are_rejected_naming_field_and_file(tmp_path, data_dir):
    good = json.loads((data_dir / "golden_controller.json").read_text())
    cases = {
        "version": lambda d: d.update(version=2),
        "inputs[1].partition.inner_peaks[2]": lambda d: d["inputs"][1]["partition"].update(
            inner_peaks=[-0.3, 0.0, -0.1]
        ),
        "error_dynamics.k": lambda d: d["error_dynamics"].update(k=[-1.0]),
        "supervisory.v_bar": lambda d: d["supervisory"].update(v_bar=-1.0),
        "adaptation.gain": lambda d: d["adaptation"].update(gain=0),
        "inputs[0].gian": lambda d: d["inputs"][0].update(gian=1.0),
        "singletons": lambda d: d.update(singletons=d["singletons"][:-1]),
    }
    for field, edit in cases.items():
        d = copy.deepcopy(good)
        edit(d)
        path = tmp_path / "bad.json"
        path.write_text(json.dumps(d))
        with pytest.raises(ConfigError) as err:
            AdaptiveFuzzyController.load(str(path))
        assert field in str(err.value) and str(path) in str(err.value), (field, str(err.value))
    text = (data_dir / "golden_controller.json").read_text()
    for cut in (0, 10, len(text) // 2, len(text) - 2):
        with pytest.raises(ConfigError, match="malformed JSON"):
            AdaptiveFuzzyController.from_json(text[:cut])


# ---------------------------------------------------------------- command line and plots


def test_cli_simulate_prints_iae_and_writes_plot(tmp_path, data_dir):
    plot, csv = tmp_path / "run.png", tmp_path / "run.csv"
    cmd = [
        sys.executable, "-m", "harmonav", "simulate", str(data_dir / "golden_controller.json"),
        "--plant", "integrator", "--reference", "sine:amplitude=0.8,omega=0.3,offset=0.2",
        "--t-final", "20", "--dt", "0.5", "--q0", "0.3", "--plot", str(plot), "--csv", str(csv),
    ]  # fmt: skip
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    _, iae, _ = load_sim(data_dir, "per_step")
    assert f"IAE = {iae:.6g}" in out
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert data.shape[0] == 41
    bad = subprocess.run(cmd[:5] + ["--plant", "warp_drive"], capture_output=True, text=True)
    assert bad.returncode == 2 and "unknown plant 'warp_drive'" in bad.stderr


def test_plots(tmp_path):
    from harmonav.plots import plot_membership, plot_surface, plot_tracking, save_figure

    c = presets.axis_controller()
    res = simulate(
        c, Plant.integrator(), Reference.sine(amplitude=1, omega=0.1), SimulationOptions(record=True)
    )
    for name, fig in (
        ("mf.png", plot_membership(c)),
        ("surface.png", plot_surface(c)),
        ("tracking.png", plot_tracking(res, c)),
    ):
        w, h = fig.get_size_inches() * 120  # save_figure's dpi
        save_figure(fig, tmp_path / name)
        image = imageio.imread(tmp_path / name)  # a PNG that decodes, of the figure's size ...
        assert abs(image.shape[1] - w) <= 2 and abs(image.shape[0] - h) <= 2, (name, image.shape)
        # ... with something drawn on it: coloured pixels (lines, surface), not only white and grey
        rgb = image[..., :3].astype(int)
        coloured = (rgb.max(axis=2) - rgb.min(axis=2)) > 60
        assert coloured.mean() > 0.002, (name, coloured.mean())
    # one line per membership function of each input
    axes = plot_membership(c).axes
    assert [len(ax.get_lines()) for ax in axes] == [part.size for part in c.fuzzy.inputs]
    with pytest.raises(ValueError, match="record=True"):
        plot_tracking(simulate(c, Plant.integrator(), Reference.constant(value=1.0)))


def test_plant_and_reference_reprs_show_their_parameters():
    from harmonav.sim import CartPole, Duffing  # noqa: F401  (used by eval(repr))

    for plant in (
        Plant.linear(a=np.array([-2.0, -3.0]), b=0.5),
        Plant.duffing(Duffing(damping=0.2, amplitude=7.0)),
        Plant.cart_pole(CartPole(pole_mass=0.3)),
        Plant.integrator(),
    ):
        again = eval(repr(plant))
        q = np.array([0.3, -0.1])[: plant.order]
        assert again.f(q, 1.0) == plant.f(q, 1.0) and again.b(q, 1.0) == plant.b(q, 1.0)
    for ref in (
        Reference.sine(amplitude=1.5, omega=0.3, phase=0.1, offset=-0.2),
        Reference.multisine(amplitudes=[1.0, 0.5], omegas=[0.1, 0.7], phases=[0.0, 1.0], offset=0.3),
        Reference.polynomial(coefficients=[0.5, 0.25, -0.125]),
        Reference.constant(value=2.0),
    ):
        again = eval(repr(ref))
        np.testing.assert_array_equal(again.evaluate(1.7, 2), ref.evaluate(1.7, 2))
