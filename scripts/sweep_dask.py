"""Runs the cases of an expanded `vsdeha sweep` plan on a Dask cluster.

`vsdeha sweep --engine dask` calls this: each case is one task, run by a worker as the same
program (`vsdeha sweep-case --cases FILE --case K`), whose JSON row comes back; the rows are
written in case order to --rows. A case that cannot be flown comes back as {"failed": message}.
Without --scheduler a LocalCluster of --workers processes, one thread each, is started (the
flights are CPU-bound Rust; a process per core); with it, the running cluster at that address
is used (its workers must see the same files at the same paths).
"""

import argparse
import json
import subprocess
import sys


def run_case(vsdeha, cases, k):
    """One case on a worker: its row, or why it failed."""
    p = subprocess.run(
        [vsdeha, "sweep-case", "--cases", cases, "--case", str(k)],
        capture_output=True,
        text=True,
    )
    if p.returncode != 0:
        return {"failed": f"case {k}: {p.stderr.strip()}"}
    return json.loads(p.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vsdeha", required=True, help="the vsdeha program")
    ap.add_argument("--cases", required=True, help="the expanded plan, cases.json")
    ap.add_argument("--count", type=int, required=True, help="how many cases")
    ap.add_argument("--rows", required=True, help="where the rows are written (JSON)")
    ap.add_argument("--scheduler", help="a running Dask scheduler's address")
    ap.add_argument("--workers", type=int, default=1, help="local cluster worker processes")
    a = ap.parse_args()

    from dask.distributed import Client, LocalCluster

    if a.scheduler:
        client = Client(a.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(
            n_workers=a.workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
        )
        client = Client(cluster)
    try:
        futures = [
            client.submit(run_case, a.vsdeha, a.cases, k, pure=False, key=f"case-{k}")
            for k in range(a.count)
        ]
        rows = client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    with open(a.rows, "w") as f:
        json.dump(rows, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
