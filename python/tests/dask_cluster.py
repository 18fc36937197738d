"""A real Dask cluster for the tests: a dask-scheduler on 127.0.0.1 (a free port) and dask-worker
processes without nannies, started and stopped by the test that asks for it."""

import json
import os
import pathlib
import subprocess
import sys
import time

import pytest

import srsplan

PYTHON = sys.executable
# A generous cap on waiting for processes to start (it only stops a hung test; no verdict depends on it).
START_CAP_S = 120


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = os.pathsep.join(p for p in [str(pathlib.Path(srsplan.__file__).parents[1]), e.get("PYTHONPATH")] if p)
    return e


class Cluster:
    """A dask-scheduler on 127.0.0.1 (a free port) and worker processes, without nannies."""

    def __init__(self, tmp_path):
        self.file = tmp_path / "scheduler.json"
        self.workers = []
        self.log = open(tmp_path / "dask.log", "w")
        self.scheduler = subprocess.Popen(
            [PYTHON, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
             "--scheduler-file", str(self.file), "--no-dashboard"], stdout=self.log, stderr=subprocess.STDOUT, env=env())
        deadline = time.monotonic() + START_CAP_S
        while not self.file.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        self.address = json.loads(self.file.read_text())["address"]
        assert self.address.startswith("tcp://127.0.0.1:")

    def add_worker(self, *extra_args, extra_env=None):
        w = subprocess.Popen(
            [PYTHON, "-m", "distributed.cli.dask_worker", self.address, "--nthreads", "1", "--nworkers", "1",
             "--no-nanny", "--no-dashboard", "--host", "127.0.0.1", *map(str, extra_args)], stdout=self.log,
            stderr=subprocess.STDOUT, env={**env(), **(extra_env or {})})
        self.workers.append(w)
        return w

    def wait_for_workers(self, n):
        from distributed import Client

        with Client(self.address, timeout=START_CAP_S) as c:
            c.wait_for_workers(n, timeout=START_CAP_S)

    def stop(self):
        for p in self.workers + [self.scheduler]:
            if p.poll() is None:
                p.terminate()
        for p in self.workers + [self.scheduler]:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self.log.close()


@pytest.fixture()
def cluster(tmp_path):
    c = Cluster(tmp_path)
    yield c
    c.stop()


@pytest.fixture(scope="module")
def shared_cluster(tmp_path_factory):
    """A scheduler and two workers for the tests that kill none."""
    c = Cluster(tmp_path_factory.mktemp("cluster"))
    c.add_worker()
    c.add_worker()
    c.wait_for_workers(2)
    yield c
    c.stop()
