"""``harmonav reproduce table1|table2``: the paper's protocol, our numbers next to the paper's."""

from __future__ import annotations

import argparse
import os
import sys
import time

from ..design.protocol import CONFIGURATIONS, Protocol, configuration, design_pair


def add_parser(sub) -> None:
    p = sub.add_parser(
        "reproduce",
        help="reproduce Table 1 or Table 2 of the paper (and test the differences)",
        description="Run the paper's protocol (HMS 10, 200 improvisations, 10 runs per configuration, nu_x = 0.01, "
        "nu_y = 0.1, dt = 1 s) for Table 1 (DyHS, 6 configurations) or Table 2 (DyHS, PSO, GA: 18 configurations). "
        "Prints and writes the table as Markdown and CSV next to the paper's numbers, Friedman and pairwise "
        "Wilcoxon-Holm tests, and plots. Resumable; runs on a local process pool or a Dask cluster.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument("table", choices=["table1", "table2"])
    p.add_argument("--runs", type=int, default=10, help="runs per configuration")
    p.add_argument(
        "--out", default="reproduce-out", help="output folder (results, tables, statistics, plots)"
    )
    p.add_argument("--resume", action="store_true", help="skip the runs already in OUT/results.jsonl")
    p.add_argument("--workers", type=int, default=0, help="local processes (0: one per core)")
    p.add_argument(
        "--scheduler", default=None, help="Dask scheduler address tcp://HOST:PORT instead of the local pool"
    )
    p.add_argument("--seed", type=int, default=0, help="run i uses seed SEED + i")
    p.add_argument("--iterations", type=int, default=200, help="improvisations per design")
    p.add_argument("--size", type=int, default=10, help="HMS / population / swarm size")
    p.add_argument("--configurations", nargs="+", default=None, help="a subset (paper names or slugs)")
    p.add_argument("--no-plots", action="store_true")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument(
        "--ship",
        default=None,
        help="also write, for each configuration, the pair of the run with the lowest training cost to this folder",
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from ..experiments.campaign import Campaign, run_campaign
    from ..experiments.stats import stats_markdown
    from ..experiments.tables import summarize, table_csv, table_markdown

    t0 = time.perf_counter()
    table = 1 if args.table == "table1" else 2
    if args.configurations:
        configs = [configuration(c) for c in args.configurations]
    elif table == 1:
        configs = [c for c in CONFIGURATIONS if c.optimizer == "DyHS"]
    else:
        configs = list(CONFIGURATIONS)
    protocol = Protocol(size=args.size, iterations=args.iterations)
    campaign = Campaign(args.table, configs, runs=args.runs, protocol=protocol, base_seed=args.seed)
    os.makedirs(args.out, exist_ok=True)
    records = run_campaign(
        campaign,
        os.path.join(args.out, "results.jsonl"),
        resume=args.resume,
        workers=args.workers or None,
        scheduler=args.scheduler,
        progress=not args.no_progress,
    )
    names = [c.name for c in configs]
    rows = summarize(records, names)
    md = table_markdown(rows, table)
    st = stats_markdown(records, names)
    _write(os.path.join(args.out, f"{args.table}.md"), md + "\n")
    _write(os.path.join(args.out, f"{args.table}.csv"), table_csv(rows, table))
    _write(os.path.join(args.out, "statistics.md"), st + "\n")
    elapsed = time.perf_counter() - t0
    print(
        f"\n{args.table}: {len(configs)} configurations x {args.runs} runs, HMS {protocol.size}, "
        f"{protocol.iterations} improvisations, nu_x = {protocol.nu_x}, nu_y = {protocol.nu_y}, dt = {protocol.dt} s, "
        f"plant simulation time {protocol.plant_simulation_time():g} s per evaluation\n"
    )
    print(md)
    print()
    print(st)
    if not args.no_plots or args.ship:
        from ..experiments.plots import save_campaign_plots

        best = {
            r["configuration"]: design_pair(
                configuration(r["configuration"]), protocol, seed=r["best_seed"]
            ).pair
            for r in rows
        }
        if args.ship:
            # shipped pairs: the run with the lowest training cost (the test references play no part)
            os.makedirs(args.ship, exist_ok=True)
            for r in rows:
                pair = design_pair(configuration(r["configuration"]), protocol, seed=r["ship_seed"]).pair
                pair.save(os.path.join(args.ship, f"{configuration(r['configuration']).slug}.json"))
            print(f"\nthe pair of lowest training cost of each configuration written to {args.ship}")
        if not args.no_plots:
            shown = {n: best[n] for n in list(best)[:3]}
            files = save_campaign_plots(records, names, os.path.join(args.out, "plots"), protocol, shown)
            print(f"{len(files)} plots written to {os.path.join(args.out, 'plots')}")
    print(
        f"\nwall time: {time.perf_counter() - t0:.1f} s (campaign and tables {elapsed:.1f} s)",
        file=sys.stdout,
    )
    return 0


def _write(path: str, text: str) -> None:
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
