"""Experiment campaigns: the paper's Tables 1 and 2 reproduced at scale, with statistics and plots.

A campaign is a list of runs (configuration x run index); each run designs an x/y
controller pair on the training references and scores it on the test references.
Runs are independent and deterministic (seeded), so they spread over a local
process pool or a Dask cluster and give the same numbers everywhere.
"""

from .campaign import Campaign, ResultsFile, Task, run_campaign, run_task
from .stats import friedman_test, holm, pairwise_wilcoxon
from .tables import PAPER_TABLE1, PAPER_TABLE2, summarize, table_csv, table_markdown

__all__ = [
    "PAPER_TABLE1",
    "PAPER_TABLE2",
    "Campaign",
    "ResultsFile",
    "Task",
    "friedman_test",
    "holm",
    "pairwise_wilcoxon",
    "run_campaign",
    "run_task",
    "summarize",
    "table_csv",
    "table_markdown",
]
