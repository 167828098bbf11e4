"""Optimiser overhead and quality, harmonav against pygmo's ihs and mealpy's OriginalHS.

Run in the benchmark's own environment (bench/optim/setup-peers.sh):

    build/bench-venv/bin/python bench/optim/peers.py overhead
    build/bench-venv/bin/python bench/optim/peers.py quality [--seeds 30]

overhead: objectives that cost next to nothing (C++ Rastrigin on both sides, Python
f(x) = x_0 on both sides), dimension 60, HMS 10, 200 iterations: the wall time of a run
divided by its evaluations (best of the same number of runs for every row).
quality: sphere, Rosenbrock, Rastrigin, Griewank and Ackley at dimension 30, 50,000
evaluations, mean and standard deviation of the final error over the seeds; every
harmonav optimiser at its own defaults, IHS and pygmo's ihs also at the published
setting of Omran & Mahdavi (2008).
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
    """Time per evaluation of each optimiser on objectives that cost next to nothing, the same
    objective on both sides of every comparison: C++ Rastrigin (harmonav's TestProblem against
    pygmo's own rastrigin, 60 cosines each) and a Python f(x) = x_0. Every row is the best of
    `repeats` runs of 10 + 2,000 evaluations."""
    rows = []
    dyhs = optim.DyHS(memory_size=HMS, iterations=ITER)
    cpp_rastrigin = optim.TestProblem(function=optim.TestFunction.rastrigin, dimension=DIM)
    rows.append(
        (
            "harmonav DyHS, C++ objective (harmonav's Rastrigin)",
            best_of(lambda: dyhs.minimize(cpp_rastrigin, record_history=False).evaluations, repeats),
        )
    )
    py_batch = optim.FunctionProblem(
        bounds=optim.Bounds.uniform(dimension=DIM, lower=-1, upper=1),
        cost=lambda X: X[:, 0].copy(),
        batch=True,
    )
    rows.append(
        (
            "harmonav DyHS, Python batch objective f(x) = x_0 (one call per iteration)",
            best_of(lambda: dyhs.minimize(py_batch).evaluations, repeats),
        )
    )
    py_single = optim.FunctionProblem(
        bounds=optim.Bounds.uniform(dimension=DIM, lower=-1, upper=1), cost=lambda x: float(x[0])
    )
    rows.append(
        (
            "harmonav DyHS, Python objective f(x) = x_0 per candidate",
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

        rows.append(
            (
                "pygmo ihs, C++ objective (pygmo's rastrigin)",
                best_of(lambda: run_pg(pg.problem(pg.rastrigin(DIM))), repeats),
            )
        )
        rows.append(
            ("pygmo ihs, Python objective f(x) = x_0", best_of(lambda: run_pg(pg.problem(Free())), repeats))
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
            model = OriginalHS(epoch=ITER, pop_size=HMS)  # HMS new harmonies per epoch: 2,000 evaluations
            model.solve(problem, seed=1)
            return HMS + ITER * HMS

        rows.append(("mealpy OriginalHS, Python objective f(x) = x_0", best_of(run_mealpy, repeats)))
    except ImportError as exc:
        rows.append((f"mealpy not available: {exc}", float("nan")))
    ref = rows[0][1]
    print(f"machine: {machine()}")
    print(
        f"optimiser overhead per evaluation (dimension {DIM}, HMS {HMS}, {ITER} iterations of DyHS = "
        f"2,000 evaluations + {HMS}, best of {repeats} runs for every row)\n"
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

#: pygmo's ihs at the setting Omran & Mahdavi (2008) published for IHS: HMS 5, HMCR 0.9,
#: PAR 0.01 -> 0.99, bw_max = (UB - LB) / 20, bw_min = 1e-4 (both distances). pygmo multiplies
#: its bw by each variable's range, so bw_max = 1/20 and bw_min = 1e-4 / range.
PYGMO_PUBLISHED = {
    "hms": 5,
    "phmcr": 0.9,
    "ppar_min": 0.01,
    "ppar_max": 0.99,
    "bw_max": 1 / 20,
    "bw_min_abs": 1e-4,
}


def quality(seeds: int, evals: int, first_seed: int) -> None:
    dim = 30
    d_hs, d_dyhs, d_ihs = optim.HS().params, optim.DyHS().params, optim.IHS().params
    paper = optim.DyHSParams.paper()
    ours = {
        # every optimiser at its own defaults; one budget of `evals` evaluations
        "HS": optim.HS(iterations=evals - d_hs.memory_size),
        "IHS": optim.IHS(iterations=evals - d_ihs.memory_size),
        "DyHS": optim.DyHS(iterations=evals // d_dyhs.memory_size - 1),
        "DyHS paper()": optim.DyHS(
            memory_size=paper.memory_size,
            hmcr_min=paper.hmcr_min,
            hmcr_max=paper.hmcr_max,
            par_min=paper.par_min,
            par_max=paper.par_max,
            bandwidth=paper.bandwidth,
            merge=paper.merge,
            iterations=evals // paper.memory_size - 1,
        ),
    }
    results: dict[tuple[str, str], list[float]] = {}
    seed_list = range(first_seed, first_seed + seeds)
    for fname, f in FUNCS.items():
        problem = optim.TestProblem(function=f, dimension=dim)
        b = optim.default_bounds(f, dim)
        rng = float(b.upper[0] - b.lower[0])
        published_ihs = optim.IHS(
            memory_size=PYGMO_PUBLISHED["hms"],
            hmcr=PYGMO_PUBLISHED["phmcr"],
            par_min=PYGMO_PUBLISHED["ppar_min"],
            par_max=PYGMO_PUBLISHED["ppar_max"],
            bandwidth_max=PYGMO_PUBLISHED["bw_max"],
            bandwidth_min=PYGMO_PUBLISHED["bw_min_abs"] / rng,
            iterations=evals - PYGMO_PUBLISHED["hms"],
        )
        for name, opt in {**ours, "IHS published": published_ihs}.items():
            results[(name, fname)] = [
                opt.minimize(problem, seed=s, record_history=False).best_cost for s in seed_list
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
            rng = UDP(fname).ub[0] - UDP(fname).lb[0]
            errs = []
            for s in seed_list:
                hms = PYGMO_PUBLISHED["hms"]
                pop = pg.population(pg.problem(UDP(fname)), size=hms, seed=s + 1)
                algo = pg.ihs(
                    gen=evals - hms,
                    phmcr=PYGMO_PUBLISHED["phmcr"],
                    ppar_min=PYGMO_PUBLISHED["ppar_min"],
                    ppar_max=PYGMO_PUBLISHED["ppar_max"],
                    bw_min=PYGMO_PUBLISHED["bw_min_abs"] / rng,
                    bw_max=PYGMO_PUBLISHED["bw_max"],
                    seed=s + 1,
                )
                pop = pg.algorithm(algo).evolve(pop)
                errs.append(float(pop.champion_f[0]))
            results[("pygmo ihs published", fname)] = errs
    except ImportError:
        pass
    names = [*ours, "IHS published"] + (
        ["pygmo ihs published"] if any(k[0] == "pygmo ihs published" for k in results) else []
    )
    print(f"machine: {machine()}")
    print(
        f"final error, dimension {dim}, {evals} evaluations, seeds {first_seed}-{first_seed + seeds - 1}: "
        "mean (std)\n"
    )
    print("| function | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for fname in FUNCS:
        cells = []
        for n in names:
            v = np.array(results[(n, fname)])
            cells.append(f"{v.mean():.3g} ({v.std(ddof=1):.2g})")
        print(f"| {fname} | " + " | ".join(cells) + " |")
    if "pygmo ihs published" in names:
        wins = [
            f for f in FUNCS if np.mean(results[("DyHS", f)]) <= np.mean(results[("pygmo ihs published", f)])
        ]
        print(
            f"\nDyHS (defaults) at least as good as pygmo's ihs (published setting) on {len(wins)} of 5: {', '.join(wins)}"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["overhead", "quality"])
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--first-seed", type=int, default=0, help="quality: seeds FIRST ... FIRST + SEEDS - 1")
    ap.add_argument("--evaluations", type=int, default=50000)
    a = ap.parse_args()
    if a.what == "overhead":
        overhead(a.repeats)
    else:
        quality(a.seeds, a.evaluations, a.first_seed)


if __name__ == "__main__":
    main()
