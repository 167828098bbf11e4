"""Optimiser overhead and quality, harmonav against pygmo's ihs and mealpy's OriginalHS.

Run in the benchmark's own environment (bench/optim/setup-peers.sh):

    build/bench-venv/bin/python bench/optim/peers.py overhead
    build/bench-venv/bin/python bench/optim/peers.py quality [--seeds 30]

overhead: a near-free objective (f(x) = x_0), dimension 60, HMS 10, 200 iterations: the
wall time of a run divided by its evaluations (best of several runs).
quality: sphere, Rosenbrock, Rastrigin, Griewank and Ackley at dimension 30, 50,000
evaluations, mean and standard deviation of the final error over the seeds.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import time

import numpy as np

from harmonav import optim

DIM, HMS, ITER = 60, 10, 200


def machine() -> str:
    try:
        model = (
            [
                line
                for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines()
                if "Model name" in line
            ][0]
            .split(":", 1)[1]
            .strip()
        )
    except Exception:  # noqa: BLE001
        model = platform.processor()
    return f"{os.cpu_count()} cores, {model}"


def best_of(fn, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        evals = fn()
        best = min(best, (time.perf_counter() - t0) / evals)
    return best


def overhead(repeats: int) -> None:
    rows = []
    # harmonav DyHS from Python, C++ objective (no Python in the loop)
    cpp_free = optim.TestProblem(function=optim.TestFunction.sphere, dimension=DIM)
    dyhs = optim.DyHS(memory_size=HMS, iterations=ITER)
    rows.append(
        (
            "harmonav DyHS, C++ objective",
            best_of(lambda: dyhs.minimize(cpp_free, record_history=False).evaluations, repeats),
        )
    )
    # harmonav DyHS with a Python objective: one call per iteration (a batch of HMS)
    py_batch = optim.FunctionProblem(
        bounds=optim.Bounds.uniform(dimension=DIM, lower=-1, upper=1),
        cost=lambda X: X[:, 0].copy(),
        batch=True,
    )
    rows.append(
        (
            "harmonav DyHS, Python batch objective",
            best_of(lambda: dyhs.minimize(py_batch).evaluations, repeats),
        )
    )
    py_single = optim.FunctionProblem(
        bounds=optim.Bounds.uniform(dimension=DIM, lower=-1, upper=1), cost=lambda x: float(x[0])
    )
    rows.append(
        (
            "harmonav DyHS, Python objective per candidate",
            best_of(lambda: dyhs.minimize(py_single).evaluations, repeats),
        )
    )
    try:
        import pygmo as pg

        class Free:
            def fitness(self, x):
                return [x[0]]

            def get_bounds(self):
                return ([-1.0] * DIM, [1.0] * DIM)

        gens = ITER * HMS  # ihs makes one harmony per generation: the same 2000 evaluations

        def run_pg(problem):
            pop = pg.population(problem, size=HMS, seed=1)
            pg.algorithm(pg.ihs(gen=gens, seed=1)).evolve(pop)
            return HMS + gens

        rows.append(("pygmo ihs, Python objective", best_of(lambda: run_pg(pg.problem(Free())), repeats)))
        rows.append(
            (
                "pygmo ihs, C++ objective (pygmo's rastrigin)",
                best_of(lambda: run_pg(pg.problem(pg.rastrigin(DIM))), repeats),
            )
        )
    except ImportError as exc:
        rows.append((f"pygmo not available: {exc}", float("nan")))
    try:
        from mealpy import FloatVar
        from mealpy.music_based.HS import OriginalHS

        def run_mealpy():
            problem = {
                "obj_func": lambda x: float(x[0]),
                "bounds": FloatVar(lb=[-1.0] * DIM, ub=[1.0] * DIM),
                "minmax": "min",
                "log_to": None,
            }
            model = OriginalHS(epoch=ITER * HMS // HMS, pop_size=HMS)
            model.solve(problem, seed=1)
            return HMS + ITER * HMS

        rows.append(("mealpy OriginalHS, Python objective", best_of(run_mealpy, max(1, repeats // 5))))
    except ImportError as exc:
        rows.append((f"mealpy not available: {exc}", float("nan")))
    ref = rows[0][1]
    print(f"machine: {machine()}")
    print(
        f"optimiser overhead per evaluation (near-free objective, dimension {DIM}, HMS {HMS}, {ITER} iterations of DyHS = 2,000 evaluations)\n"
    )
    print("| optimiser | us per evaluation | ratio to harmonav DyHS (C++ objective) |")
    print("|---|---|---|")
    for name, t in rows:
        print(f"| {name} | {t * 1e6:.3f} | {t / ref:.1f} |")


FUNCS = {
    "sphere": optim.TestFunction.sphere,
    "rosenbrock": optim.TestFunction.rosenbrock,
    "rastrigin": optim.TestFunction.rastrigin,
    "griewank": optim.TestFunction.griewank,
    "ackley": optim.TestFunction.ackley,
}


def quality(seeds: int, evals: int) -> None:
    dim, hms = 30, 10
    ours = {
        "HS": optim.HS(memory_size=hms, iterations=evals - hms, bandwidth=0.001),
        "IHS": optim.IHS(memory_size=hms, iterations=evals - hms),
        "DyHS": optim.DyHS(memory_size=hms, iterations=evals // hms - 1, bandwidth=0.001),
    }
    results: dict[tuple[str, str], list[float]] = {}
    for fname, f in FUNCS.items():
        problem = optim.TestProblem(function=f, dimension=dim)
        for name, opt in ours.items():
            results[(name, fname)] = [
                opt.minimize(problem, seed=s, record_history=False).best_cost for s in range(seeds)
            ]
    try:
        import pygmo as pg

        class UDP:
            """Our test function as a pygmo problem (the same code evaluates both sides)."""

            def __init__(self, fname):
                self.fname = fname
                b = optim.default_bounds(FUNCS[fname], dim)
                self.lb, self.ub = list(b.lower), list(b.upper)
                self._p = None

            def __getstate__(self):
                return {"fname": self.fname, "lb": self.lb, "ub": self.ub, "_p": None}

            def fitness(self, x):
                if self._p is None:
                    self._p = optim.TestProblem(function=FUNCS[self.fname], dimension=dim)
                return [self._p.cost(np.asarray(x))]

            def get_bounds(self):
                return (self.lb, self.ub)

        for fname in FUNCS:
            errs = []
            for s in range(seeds):
                pop = pg.population(pg.problem(UDP(fname)), size=hms, seed=s + 1)
                pop = pg.algorithm(pg.ihs(gen=evals - hms, seed=s + 1)).evolve(pop)
                errs.append(float(pop.champion_f[0]))
            results[("pygmo ihs", fname)] = errs
    except ImportError:
        pass
    names = list(ours) + (["pygmo ihs"] if any(k[0] == "pygmo ihs" for k in results) else [])
    print(f"machine: {machine()}")
    print(f"final error, dimension {dim}, {evals} evaluations, HMS {hms}, {seeds} seeds: mean (std)\n")
    print("| function | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for fname in FUNCS:
        cells = []
        for n in names:
            v = np.array(results[(n, fname)])
            cells.append(f"{v.mean():.3g} ({v.std(ddof=1):.2g})")
        print(f"| {fname} | " + " | ".join(cells) + " |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["overhead", "quality"])
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--evaluations", type=int, default=50000)
    a = ap.parse_args()
    if a.what == "overhead":
        overhead(a.repeats)
    else:
        quality(a.seeds, a.evaluations)


if __name__ == "__main__":
    main()
