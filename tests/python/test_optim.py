"""harmonav.optim from Python: settings, determinism, schedules, Python problems."""

import math

import numpy as np
import pytest

import harmonav
from harmonav import optim


def test_bad_settings_name_the_field():
    with pytest.raises(harmonav.ConfigError) as e:
        optim.HS(hmcr=1.2)
    assert e.value.field == "hmcr"
    with pytest.raises(harmonav.ConfigError) as e:
        optim.DyHS(hmcr_min=0.9, hmcr_max=0.5)
    assert e.value.field == "hmcr_min"
    with pytest.raises(ValueError):
        optim.Bounds(lower=np.array([0.0, 2.0]), upper=np.array([1.0, 1.0]))
    with pytest.raises(harmonav.ConfigError) as e:
        optim.Bounds(lower=np.array([]), upper=np.array([]))
    assert e.value.field == "bounds"


def test_repr_shows_every_field():
    r = repr(optim.DyHS(memory_size=7, bandwidth=0.05))
    for key in (
        "memory_size=7",
        "hmcr_min",
        "hmcr_max",
        "par_min",
        "par_max",
        "bandwidth=0.05",
        "merge",
        "iterations",
    ):
        assert key in r


@pytest.mark.parametrize("name", optim.OPTIMIZERS)
def test_make_optimizer_keeps_the_optimisers_own_defaults(name):
    cls = getattr(optim, name)
    assert repr(optim.make_optimizer(name.lower())) == repr(cls())
    sized = repr(optim.make_optimizer(name, size=7, iterations=3))
    assert "=7," in sized and "iterations=3," in sized
    with pytest.raises(harmonav.ConfigError, match="optimizer: unknown optimiser 'Dyhs2'"):
        optim.make_optimizer("Dyhs2")


@pytest.mark.parametrize("name", optim.OPTIMIZERS)
def test_same_seed_same_result_whatever_the_threads(name):
    p = optim.TestProblem(function=optim.TestFunction.rastrigin, dimension=8)
    opt = optim.make_optimizer(name, iterations=80)
    a = opt.minimize(p, seed=5, threads=1)
    b = opt.minimize(p, seed=5, threads=2)
    c = opt.minimize(p, seed=6, threads=1)
    np.testing.assert_array_equal(a.best_x, b.best_x)
    np.testing.assert_array_equal(a.history["best"], b.history["best"])
    assert not np.array_equal(a.best_x, c.best_x)
    assert np.all(np.diff(a.history["best"]) <= 0)  # the best never worsens


def test_dyhs_schedule_from_the_history():
    p = optim.TestProblem(function=optim.TestFunction.sphere, dimension=4)
    opt = optim.DyHS(iterations=50, hmcr_min=0.5, hmcr_max=0.9, par_min=0.2, par_max=0.6, bandwidth=0.02)
    h = opt.minimize(p).history
    g = h["iteration"][1:]
    np.testing.assert_allclose(h["hmcr"][1:], 0.5 + (0.9 - 0.5) / 50 * g, rtol=0, atol=1e-12)  # eq. (17)
    np.testing.assert_allclose(h["par"][1:], 0.2 + (0.6 - 0.2) / 50 * g, rtol=0, atol=1e-12)
    assert np.all(h["bandwidth"][1:] == 0.02)
    assert np.isnan(h["hmcr"][0])
    np.testing.assert_array_equal(h["evaluations"], 10 * (h["iteration"] + 1))


def test_python_functions_single_and_batch():
    calls = []

    def batch_cost(X):
        calls.append(X.shape)
        return ((X - 0.3) ** 2).sum(axis=1)

    r = optim.minimize(batch_cost, [-1] * 3, [1] * 3, batch=True, seed=1)
    assert r.best_cost < 1e-3
    assert calls[0] == (10, 3) and calls[1] == (10, 3)  # one call per iteration, one row per candidate
    r1 = optim.minimize(
        lambda x: float(np.abs(x).sum()), [-2, -2], [2, 2], optimizer=optim.PSO(iterations=100)
    )
    assert r1.best_cost < 1e-2
    assert r1.population.shape == (10, 2)
    bad = optim.FunctionProblem(
        bounds=optim.Bounds.uniform(dimension=2, lower=0, upper=1), cost=lambda X: [1.0], batch=True
    )
    with pytest.raises(harmonav.ConfigError):
        optim.DyHS(iterations=2).minimize(bad)


def test_callback_stops_and_sees_records():
    seen = []
    p = optim.TestProblem(function=optim.TestFunction.ackley, dimension=5)
    r = optim.GA(iterations=100).minimize(p, callback=lambda rec: seen.append(rec.best) or rec.iteration < 7)
    assert r.stop_reason == "callback"
    assert r.iterations == 7
    assert len(seen) == 8


def test_test_problem_cost_matches_the_formula():
    p = optim.TestProblem(function=optim.TestFunction.griewank, dimension=3)
    x = np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 0.0]])
    expected = 1 + (x**2).sum(axis=1) / 4000 - np.prod(np.cos(x / np.sqrt([1, 2, 3])), axis=1)
    np.testing.assert_allclose(p.cost(x), expected, rtol=1e-14)
    assert p.cost(np.zeros(3)) == pytest.approx(0.0, abs=1e-15)
    np.testing.assert_array_equal(optim.default_bounds(optim.TestFunction.ackley, 2).upper, [32.768, 32.768])


@pytest.mark.parametrize("name", optim.OPTIMIZERS)
def test_each_optimiser_takes_its_settings_from_its_parameter_class(name):
    """One list of fields per optimiser: the constructor's keywords, their defaults, the repr and
    ``params`` are those of its parameter class (STYLE.md item 1)."""
    cls, params = getattr(optim, name), getattr(optim, f"{name}Params")
    fields = params.fields
    assert fields[-4:] == ["iterations", "target_cost", "max_seconds", "max_evaluations"]
    assert cls.__init__.__doc__.splitlines()[0] == params.__init__.__doc__.splitlines()[0]
    assert cls().params == params()
    for doc in (cls.__init__.__doc__, params.__init__.__doc__):
        for field in fields:
            assert f"\n    {field}: " in doc, (name, field)
    rep = repr(cls())
    assert (
        rep.startswith(f"{name}(")
        and [p.split("=")[0] for p in rep[len(name) + 1 : -1].split(", ")] == fields
    )
    assert eval(rep, {**vars(optim), "inf": float("inf")}).params == cls().params  # noqa: S307
    default = params()
    for field in fields:
        value = getattr(default, field)
        if isinstance(value, optim.MergeRule):
            candidates = [optim.MergeRule.pairwise]
        elif isinstance(value, int):
            candidates = [value + 3]
        elif math.isinf(value):
            candidates = [1e-3 if value < 0 else 60.0]
        else:  # another value the settings accept (a min stays below its max)
            candidates = [value * 0.9, value * 1.05, 0.5 * (value + 1.0), 0.5 * value, value + 1.0]
        kwargs = None
        for c in candidates:
            try:
                default.replace(**{field: c})
            except harmonav.ConfigError:
                continue
            kwargs = {field: c}
            break
        assert kwargs is not None, (name, field)
        got = cls(**kwargs).params
        assert getattr(got, field) == kwargs[field] != value, (name, field)
        assert got == default.replace(**kwargs), (name, field)
    with pytest.raises(TypeError, match=rf"{name}\(\) got an unexpected keyword argument 'colour'"):
        cls(colour=1)
    with pytest.raises(TypeError, match=rf"{name}\(\): iterations takes int, got 2.5 \(float\)"):
        cls(iterations=2.5)
    with pytest.raises(TypeError):
        cls(10)  # keyword-only
