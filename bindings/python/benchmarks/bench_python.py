"""Performance figures of the Python package (issue: Python and Dask), printed as one table.

    python bindings/python/benchmarks/bench_python.py [--quick]

1. Batch linear analysis through Python on one thread: analyses per second (the Rust rate of the
   same work is `cargo bench -p stay-cable --bench batch`, run on the same machine).
2. A 16-run fixed-rivulet vortex ensemble on a Dask LocalCluster of 1 and of 2 workers (one
   thread each): the wall-clock ratio.
Best of `repeats` runs for 1; one run each for 2 (each run is several seconds).
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np

import stay_cable as sc


def cpu() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def linear_rate(n: int, repeats: int) -> float:
    scenario = sc.Scenario(sc.CableParams.light())
    U = np.linspace(9.0, 16.0, n)
    phi0, ok = sc.equilibrium(scenario, U)
    assert ok.all()
    Rc = np.full(n, 0.005)
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        sc.analyse(scenario, U, Rc, phi0, threads=1)
        best = min(best, time.perf_counter() - t)
    return n / best


def ensemble_time(workers: int, runs: int, average_s: float) -> float:
    from distributed import Client, LocalCluster

    from stay_cable import distributed as scd

    scenario = sc.Scenario(sc.CableParams.light())
    angles = list(np.linspace(20.0, 95.0, runs))
    with LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            client.submit(lambda: 0).result()  # workers up
            t = time.perf_counter()
            scd.vortex_runs(
                client, scenario, angles, time_step_factor=0.2, transient_s=0.2,
                average_s=average_s, history=False,
            )
            return time.perf_counter() - t


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="smaller problems")
    args = parser.parse_args()
    n = 20_000 if args.quick else 200_000
    rate = linear_rate(n, 3 if args.quick else 5)
    average = 0.3 if args.quick else 1.0
    one = ensemble_time(1, 16, average)
    two = ensemble_time(2, 16, average)
    print(f"CPU: {cpu()}")
    print(f"batch linear analysis, 1 thread, {n} points: {rate:.3e} analyses/s")
    print(f"16-run vortex ensemble (dT 0.2 R/U, {0.2 + average} s each): 1 worker {one:.2f} s, "
          f"2 workers {two:.2f} s, speed-up {one / two:.2f}x")


if __name__ == "__main__":
    main()
