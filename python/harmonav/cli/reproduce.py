"""``harmonav reproduce table1|table2``: the paper's protocol, our numbers next to the paper's."""

from __future__ import annotations

import os
import sys
import time

from .._files import write_text_atomic
from ..design.protocol import CONFIGURATIONS, Protocol, configuration, design_pair
from . import _args
from ._help import HelpFormatter


def add_parser(sub) -> None:
    p = sub.add_parser(
        "reproduce",
        help="reproduce Table 1 or Table 2 of the paper (and test the differences)",
        description="Run the paper's protocol (HMS 10, 200 improvisations, 10 runs per configuration, nu_x = 0.01, "
        "nu_y = 0.1, dt = 1 s) for Table 1 (DyHS, 6 configurations) or Table 2 (DyHS, PSO, GA: 18 configurations), "
        "then let every run's designed pair navigate the simulated environments I and II (at the sampling time and "
        "speed it was designed for). Prints and writes the tables as Markdown and CSV next to the paper's numbers, "
        "Friedman and pairwise Wilcoxon-Holm tests, and plots. --protocol navigation designs for the navigation "
        "loop instead (dt 0.1 s, references recorded from navigation runs). Resumable; runs on a local process "
        "pool or a Dask cluster.",
        formatter_class=HelpFormatter,
    )
    p.add_argument(
        "table",
        choices=["table1", "table2", "claims"],
        help="table1: the six DyHS configurations; table2: all 18, with the claims of sect. 4.4-5 after the "
        "tables; claims: the claims alone (Table 2's design campaign, no navigation)",
    )
    p.add_argument(
        "--protocol",
        choices=["paper", "paper-goal", "navigation"],
        default="paper",
        help="the paper's (dt 1 s, generated paths at 0.15 m/s) or the navigation protocol (docs/design.md)",
    )
    p.add_argument("--runs", type=_args.integer(1, 100_000), default=10, help="runs per configuration")
    p.add_argument(
        "--out", default="reproduce-out", help="output folder (results, tables, statistics, plots)"
    )
    p.add_argument("--resume", action="store_true", help="skip the runs already in OUT/results.jsonl")
    p.add_argument("--workers", type=_args.threads, default=0, help="local processes (0: one per core)")
    p.add_argument(
        "--scheduler", default=None, help="Dask scheduler address tcp://HOST:PORT instead of the local pool"
    )
    p.add_argument("--seed", type=_args.seed, default=0, help="run i uses seed SEED + i")
    p.add_argument("--iterations", type=_args.count, default=200, help="improvisations per design")
    p.add_argument("--size", type=_args.count, default=10, help="HMS / population / swarm size")
    p.add_argument("--configurations", nargs="+", default=None, help="a subset (paper names or slugs)")
    p.add_argument(
        "--no-environments",
        action="store_true",
        help="skip the navigation case study (environments I and II): the design campaign alone",
    )
    p.add_argument(
        "--robot",
        default="",
        help="robot file (format harmonav.robot) to design for and navigate with; default: the paper's robot",
    )
    p.add_argument(
        "--no-claims",
        action="store_true",
        help="table2: skip the claims (and the equal-evaluation campaign of the HASBA-Pref configurations)",
    )
    p.add_argument(
        "--no-plots", action="store_true", help="write no plots (results, tables and statistics only)"
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.add_argument(
        "--ship",
        default=None,
        help="also write, for each configuration, the pair of the run with the lowest training cost to this folder",
    )
    p.set_defaults(run=run)


def run(args) -> int:
    from ..control import ControllerPair
    from ..experiments.campaign import Campaign
    from ..experiments.navigation import ENVIRONMENTS
    from ..experiments.stats import campaign_statistics_markdown
    from ..experiments.tables import summarize, table_csv, table_markdown

    t0 = time.perf_counter()
    table = 1 if args.table == "table1" else 2
    claims_only = args.table == "claims"
    if claims_only:
        args.no_environments = True
        args.no_plots = True
    if args.configurations:
        configs = [configuration(c) for c in args.configurations]
    elif table == 1:
        configs = [c for c in CONFIGURATIONS if c.optimizer == "DyHS"]
    else:
        configs = list(CONFIGURATIONS)
    from .design import check_speed, protocol_robot

    robot = protocol_robot(args.protocol, args.robot, None)
    protocol = Protocol.preset(
        args.protocol, size=args.size, iterations=args.iterations, **({"robot": robot} if robot else {})
    )
    check_speed(protocol)
    environments = () if args.no_environments else ENVIRONMENTS
    campaign = Campaign(
        "table2" if claims_only else args.table,
        configs,
        runs=args.runs,
        protocol=protocol,
        base_seed=args.seed,
        environments=environments,
    )
    os.makedirs(args.out, exist_ok=True)
    timings: dict = {}
    records = run_campaign_as_asked(args, campaign, "results.jsonl", timings=timings)
    names = [c.name for c in configs]
    claims_md = ""
    claims_s = 0.0
    if claims_only or (table == 2 and not args.no_claims):
        claims_md, claims_s = run_claims(args, campaign, records, protocol)
    if claims_only:
        print(
            f"\nclaims of sect. 4.4-5: {len(configs)} configurations x {args.runs} runs, {protocol.name} protocol "
            f"(HMS {protocol.size}, {protocol.iterations} improvisations)\n"
        )
        print(claims_md)
        print(f"\n(written to {os.path.join(args.out, 'claims.md')} and claims.csv)")
        print(
            f"\nwall time: design campaign {timings['design_s']:.1f} s, equal-evaluation campaign {claims_s:.1f} s, "
            f"total {time.perf_counter() - t0:.1f} s"
        )
        return 0
    rows = summarize(records, names, environments)
    md = table_markdown(rows, table, environments)
    st = campaign_statistics_markdown(records, names, environments)
    write_text_atomic(os.path.join(args.out, f"{args.table}.md"), md + "\n")
    write_text_atomic(os.path.join(args.out, f"{args.table}.csv"), table_csv(rows, table))
    write_text_atomic(os.path.join(args.out, "statistics.md"), st + "\n")
    t_tables = time.perf_counter()
    print(
        f"\n{args.table}: {len(configs)} configurations x {args.runs} runs, {protocol.name} protocol: HMS "
        f"{protocol.size}, {protocol.iterations} improvisations, nu_x = {protocol.nu_x}, nu_y = {protocol.nu_y}, "
        f"dt = {protocol.dt} s, references at {protocol.reference_speed:g} m/s, plant simulation time "
        f"{protocol.plant_simulation_time():g} s per evaluation"
    )
    if environments:
        print(
            f"navigation case study: every run's pair in {' and '.join(environments)} (robot width 0.4 m, "
            "floor-map planner, on the pair's robot at its own dt, v_ref and first-step rate; a run without "
            "0.25 m of progress in 40 s ends as a timeout)"
        )
    print()
    print(md)
    print()
    print(campaign_statistics_markdown(records, names, environments, significant_only=True))
    print(f"\n(every pair's test: {os.path.join(args.out, 'statistics.md')})")
    if claims_md:
        print("\n### The paper's claims (sect. 4.4-5), test IAE of the simulation case study\n")
        print(claims_md.split("\n\n**")[0])
        print(f"\n(every comparison: {os.path.join(args.out, 'claims.md')}, claims.csv)")
    pairs = {(r["configuration"], r["seed"]): r["pair"] for r in records if "pair" in r}

    def pair_of(name: str, seed: int):
        if (name, seed) in pairs:
            return ControllerPair.from_json(pairs[(name, seed)])
        return design_pair(configuration(name), protocol, seed=seed).pair  # an older results file

    if args.ship:
        # shipped pairs: the run with the lowest training cost (the test references play no part)
        os.makedirs(args.ship, exist_ok=True)
        for r in rows:
            pair_of(r["configuration"], r["ship_seed"]).save(
                os.path.join(args.ship, f"{configuration(r['configuration']).slug}.json")
            )
        print(f"\nthe pair of lowest training cost of each configuration written to {args.ship}")
    if not args.no_plots:
        from ..experiments.plots import save_campaign_plots

        shown = {r["configuration"]: pair_of(r["configuration"], r["best_seed"]) for r in rows[:3]}
        files = save_campaign_plots(records, names, os.path.join(args.out, "plots"), protocol, shown)
        print(f"{len(files)} plots written to {os.path.join(args.out, 'plots')}")
    total = time.perf_counter() - t0
    print(
        f"\nwall time: design campaign {timings['design_s']:.1f} s ({timings['designed']} runs designed), "
        f"navigation evaluation {timings['navigation_s']:.1f} s ({timings['navigated']} runs navigated"
        f"{'' if environments else ', --no-environments'}), "
        + (f"equal-evaluation campaign {claims_s:.1f} s, " if claims_md else "")
        + f"tables {t_tables - t0 - timings['design_s'] - timings['navigation_s'] - claims_s:.1f} s, "
        f"total {total:.1f} s",
        file=sys.stdout,
    )
    return 0


def run_campaign_as_asked(args, campaign, file_name: str, timings: dict | None = None) -> list[dict]:
    """run_campaign with the command line's --resume, --workers, --scheduler and --no-progress,
    its records in `file_name` in the output folder."""
    from ..experiments.campaign import run_campaign

    return run_campaign(
        campaign,
        os.path.join(args.out, file_name),
        resume=args.resume,
        workers=args.workers or None,
        scheduler=args.scheduler,
        progress=not args.no_progress,
        timings=timings,
    )


def run_claims(args, campaign, records: list[dict], protocol) -> tuple[str, float]:
    """The claims at equal iterations (the campaign's records) and at equal evaluations (the
    HASBA-Pref configurations designed again with half the improvisations, the rest as they are);
    writes claims.md and claims.csv; returns the Markdown and the seconds of the second campaign."""
    import dataclasses

    from ..experiments.campaign import Campaign
    from ..experiments.claims import claims_csv, claims_markdown, evaluate_claims

    t0 = time.perf_counter()
    pref = [c for c in campaign.configurations if c.strategy == "pref"]
    equal_evals = records
    if pref:
        second = Campaign(
            "claims-equal-evaluations",
            pref,
            runs=campaign.runs,
            protocol=dataclasses.replace(protocol, budget="evaluations"),
            base_seed=campaign.base_seed,
        )
        redone = run_campaign_as_asked(args, second, "results_equal_evaluations.jsonl")
        equal_evals = [r for r in records if r["configuration"] not in {c.name for c in pref}] + redone
    seconds = time.perf_counter() - t0
    budgets = {
        "equal iterations": evaluate_claims(records),
        "equal evaluations": evaluate_claims(equal_evals),
    }
    md = claims_markdown(budgets)
    write_text_atomic(os.path.join(args.out, "claims.md"), md + "\n")
    write_text_atomic(os.path.join(args.out, "claims.csv"), claims_csv(budgets))
    return md, seconds
