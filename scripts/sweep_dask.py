"""Runs the cases of an expanded `vsdeha sweep` plan on a Dask cluster.

`vsdeha sweep --engine dask` calls this: each case is one task, run by a worker as the same
program (`vsdeha sweep-case --cases FILE --case K`), whose JSON row comes back; the rows are
written in case order to --rows. A case that fails in any way (the program's error, output that
is not a row, a worker lost) comes back as {"failed": message}, the other rows kept. Without
--scheduler a LocalCluster of --workers processes, one thread each, is started (the flights are
CPU-bound Rust; a process a core) and closed at the end; with it, the running cluster at that
address is used (its workers must see the same files at the same paths).
"""

import argparse
import contextlib
import json
import subprocess
import sys
import uuid


def run_case(vsdeha, cases, k):
    """One case on a worker: its row, or why it failed."""
    p = subprocess.run(
        [vsdeha, "sweep-case", "--cases", cases, "--case", str(k)],
        capture_output=True,
        text=True,
    )
    if p.returncode != 0:
        return {"failed": f"case {k}: {p.stderr.strip()}"}
    try:
        return json.loads(p.stdout)
    except ValueError as e:
        return {"failed": f"case {k}: its output is not a row ({e}): {p.stdout[:200]!r}"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vsdeha", required=True, help="the vsdeha program")
    ap.add_argument("--cases", required=True, help="the expanded plan, cases.json")
    ap.add_argument("--count", type=int, required=True, help="how many cases")
    ap.add_argument("--rows", required=True, help="where the rows are written (JSON)")
    ap.add_argument("--scheduler", help="a running Dask scheduler's address")
    ap.add_argument("--workers", type=int, default=1, help="local cluster worker processes")
    a = ap.parse_args()

    from dask.distributed import Client, LocalCluster, progress

    # a key of this run's own: a shared cluster keeps other sweeps' results under theirs
    run = uuid.uuid4().hex
    with contextlib.ExitStack() as stack:
        if a.scheduler:
            client = stack.enter_context(Client(a.scheduler))
        else:
            cluster = stack.enter_context(
                LocalCluster(
                    n_workers=a.workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                )
            )
            client = stack.enter_context(Client(cluster))
        futures = [
            client.submit(run_case, a.vsdeha, a.cases, k, pure=False, key=f"vsdeha-{run}-{k}")
            for k in range(a.count)
        ]
        progress(futures)
        rows = []
        for k, f in enumerate(futures):
            try:
                rows.append(f.result())
            except Exception as e:  # a worker lost, a task cancelled
                rows.append({"failed": f"case {k}: {type(e).__name__}: {e}"})
    with open(a.rows, "w") as f:
        json.dump(rows, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
