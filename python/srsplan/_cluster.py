"""The Dask client of a sweep or a split benchmark: an existing cluster's scheduler, or a LocalCluster here."""

import logging
import os
import time


def connect(scheduler=None, workers=None):
    """(client, cluster, start_s): a Client of the scheduler at `scheduler`, or of a new LocalCluster of
    `workers` processes (default one per core) with one thread each (cluster None for a scheduler);
    start_s is the wall time of starting the cluster and connecting to it.

    The local workers are forked from this process rather than spawned: a spawned worker starts a fresh
    interpreter that imports distributed, numpy and srsplan again (seconds on a loaded machine, longer
    than a sweep's short cells), a forked one has them already."""
    import dask
    from distributed import Client, LocalCluster

    logging.getLogger("distributed").setLevel(logging.ERROR)
    start = time.perf_counter()
    if scheduler:
        return Client(scheduler), None, time.perf_counter() - start
    with dask.config.set({"distributed.worker.multiprocessing-method": "fork"}):
        # No dashboard; the scheduler's HTTP server (health routes, started even without one) on a free port:
        # its default, 8787, is taken by any other cluster on the machine (a warning on stderr).
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None, host="127.0.0.1",
                               scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
    client = Client(cluster)
    return client, cluster, time.perf_counter() - start


def close(client, cluster):
    client.close()
    if cluster is not None:
        cluster.close()
