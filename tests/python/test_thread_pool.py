"""The optimisers' thread pool when threads cannot be started: an error naming the
thread count, not a deadlock, and the process goes on working."""

from __future__ import annotations

import subprocess
import sys
import textwrap

CHILD = textwrap.dedent(
    """
    import resource, sys
    from harmonav import ConfigError, optim
    prob = optim.TestProblem(function=optim.TestFunction.sphere, dimension=3)
    opt = optim.make_optimizer("DyHS", iterations=5)
    opt.minimize(prob, seed=0, threads=2)  # what the process needs is mapped before the limit
    # each thread reserves a 64 MiB stack: 400 cannot fit in the address space left
    resource.setrlimit(resource.RLIMIT_STACK, (64 << 20, resource.RLIM_INFINITY))
    vm = int(open("/proc/self/status").read().split("VmSize:")[1].split()[0]) * 1024
    resource.setrlimit(resource.RLIMIT_AS, (vm + (1 << 30), resource.RLIM_INFINITY))
    try:
        opt.minimize(prob, seed=0, threads=400)
        print("no error")
    except ConfigError as exc:
        print("error", exc.field, exc, flush=True)
    print("after", opt.minimize(prob, seed=0, threads=1).best_cost >= 0.0, flush=True)
    """
)


def test_a_failed_thread_start_is_an_error_not_a_deadlock():
    out = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].startswith("error threads "), out.stdout
    assert "400" in lines[0]
    assert lines[1] == "after True"
