"""Parameter studies on Dask (dask.distributed).

    from geomech.study import run_study
    results = run_study(fn, [dict(a=1.0), dict(a=2.0)])                 # LocalCluster
    results = run_study(fn, points, scheduler="tcp://host:8786")         # a real cluster

fn(point) is called once per point (a dict) and must be picklable: a module-level function,
e.g. those of geomech.studies. Results come back in the order of `points`.

A multi-machine cluster (python/README.md): on one machine `dask scheduler` (it prints
tcp://HOST:8786), on every worker machine
    PYTHONPATH=/path/to/build/python OMP_NUM_THREADS=1 dask worker tcp://HOST:8786 \\
        --nworkers 2 --nthreads 1
(the same build of geomech and the data files at the same paths on every machine), then pass
scheduler="tcp://HOST:8786".
"""
import os
import time


def local_cluster(n_workers=2, threads_per_worker=1, **kwargs):
    """A LocalCluster of worker processes (one thread each: the element test is single
    threaded and each worker then uses one core). Dashboard off unless asked for."""
    from dask.distributed import LocalCluster
    kwargs.setdefault("dashboard_address", None)
    kwargs.setdefault("processes", True)
    # Workers import geomech: make sure the package folder is on their path.
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    path = os.environ.get("PYTHONPATH", "")
    if here not in path.split(os.pathsep):
        os.environ["PYTHONPATH"] = here + (os.pathsep + path if path else "")
    return LocalCluster(n_workers=n_workers, threads_per_worker=threads_per_worker, **kwargs)


def run_study(fn, points, scheduler=None, client=None, n_workers=2, threads_per_worker=1,
              batch=None):
    """Runs fn(point) for every point on Dask and returns the results in order.

    scheduler  None: an embedded LocalCluster(n_workers) started and closed here; else the
               address of a running scheduler ("tcp://host:8786")
    client     an existing dask.distributed.Client (overrides scheduler): reuse it for
               several studies
    batch      points per task (default: about 4 tasks per worker), to amortise the
               per-task overhead of a few ms
    """
    from dask.distributed import Client
    points = list(points)
    own_cluster = own_client = None
    if client is None:
        if scheduler is None:
            own_cluster = local_cluster(n_workers, threads_per_worker)
            client = own_client = Client(own_cluster)
        else:
            client = own_client = Client(scheduler)
    try:
        workers = max(1, len(client.scheduler_info()["workers"]))
        b = batch or max(1, len(points) // (4 * workers))
        chunks = [points[i:i + b] for i in range(0, len(points), b)]
        futures = client.map(_run_chunk, [fn] * len(chunks), chunks, pure=False)
        out = []
        for part in client.gather(futures):
            out.extend(part)
        return out
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()


def _run_chunk(fn, chunk):
    return [fn(p) for p in chunk]


def run_serial(fn, points):
    """The same study as a plain loop (the reference for run_study)."""
    return [fn(p) for p in points]


def timed(f, *args, **kwargs):
    """(result, wall seconds)."""
    t0 = time.perf_counter()
    r = f(*args, **kwargs)
    return r, time.perf_counter() - t0
