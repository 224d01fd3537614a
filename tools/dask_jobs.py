"""Independent jobs as tasks on Dask distributed, shared by tools/series.py (matches) and tools/tune.py (PSO
particles): a local cluster (--workers N) or a running one (--scheduler tcp://HOST:PORT), one retry on another
worker, and a stop event that ends every running job on Ctrl-C.

A job is `fn(item, stop)` run on a worker: it returns its result or raises; `stop()` turns true when the driver
was interrupted. Results come back with the name of the worker that ran the job.
"""
import os
import subprocess
import sys
import time


def add_arguments(ap, what):
    """The Dask options of a driver; `what` names a job in the help ("match", "particle")."""
    ap.add_argument("--workers", type=int, nargs="?", const=os.cpu_count() or 1, metavar="N",
                    help=f"run each {what} as a task on a local Dask cluster of N worker processes "
                         "(default N: one per core)")
    ap.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on a running Dask cluster")
    ap.add_argument("--project-dir", help="the project's path on the Dask workers (default: this one's)")


def check_arguments(ap, a):
    if a.workers is not None and a.workers < 1:
        ap.error("--workers must be >= 1")
    if a.workers and a.scheduler:
        ap.error("--workers and --scheduler exclude each other")
    if a.scheduler and not a.scheduler.startswith(("tcp://", "tls://", "inproc://", "ucx://")):
        ap.error(f"--scheduler {a.scheduler}: expected an address like tcp://HOST:8786")


def ensure_distributed(script, tool):
    """Dask distributed importable, or `script` re-run by the interpreter that has it (Debian's
    python3-distributed belongs to /usr/bin/python3, which need not be the python3 on PATH)."""
    try:
        import distributed  # noqa: F401
        return
    except ImportError:
        pass
    system = "/usr/bin/python3"
    if (os.path.exists(system) and os.path.realpath(sys.executable) != os.path.realpath(system)
            and not os.environ.get("FS_DASK_REEXEC")):
        os.environ["FS_DASK_REEXEC"] = "1"
        os.execv(system, [system, os.path.abspath(script)] + sys.argv[1:])
    sys.exit(f"{tool}: --workers / --scheduler need Dask distributed (Debian: python3-distributed; "
             "PyPI: distributed)")


def run_process(cmd, timeout, stop, what, cwd=None):
    """Runs `cmd`; returns its stdout. Raises RuntimeError when it fails, runs past `timeout` s or `stop()`
    turns true (then it is terminated; it also gets SIGTERM if this process dies, Linux's parent-death
    signal, so a stopped worker leaves nothing behind)."""
    import ctypes
    import signal

    def die_with_parent():
        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
        except OSError:
            pass
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd,
                            preexec_fn=die_with_parent)
    start = time.monotonic()
    while True:
        try:
            out, err = proc.communicate(timeout=1.0)
            break
        except subprocess.TimeoutExpired:
            late = time.monotonic() - start > timeout
            if late or (stop and stop()):
                proc.terminate()
                try:
                    proc.communicate(timeout=15)
                except subprocess.TimeoutExpired:
                    proc.kill()
                raise RuntimeError(f"{what} " + (f"ran past {timeout} s" if late else "stopped"))
    if proc.returncode != 0:
        raise RuntimeError(f"{what} failed (exit {proc.returncode}): {err.strip()[-400:]}")
    return out


def _task(fn, item, stop_name):
    """One job on a worker. Never raises: an error comes back as {"error": ...} with the worker's address,
    so the driver can retry it elsewhere."""
    import distributed
    worker = distributed.get_worker()
    stop_event = distributed.Event(stop_name)
    try:
        return {"value": fn(item, stop_event.is_set), "worker": worker.address, "name": str(worker.name)}
    except Exception as e:  # noqa: BLE001 (reported to the driver)
        return {"error": str(e), "worker": worker.address}


class Cluster:
    """A Dask client on a local cluster of `workers` processes or on `scheduler`; use with `with`."""

    def __init__(self, workers=None, scheduler=None):
        import cloudpickle
        import distributed
        # Workers need not have tools/ on their path: this module travels with the tasks.
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
        self.cluster = None
        if scheduler:
            self.client = distributed.Client(scheduler)
        else:
            self.cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                    host="127.0.0.1", dashboard_address="127.0.0.1:0")
            self.client = distributed.Client(self.cluster)
        self.stop_name = f"fs-stop-{os.getpid()}-{time.time_ns()}"
        self.stop = distributed.Event(self.stop_name, client=self.client)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.client.close()
        if self.cluster:
            self.cluster.close()

    def run(self, fn, items, report, tool):
        """Runs fn(item, stop) for every (key, item) of `items` as tasks, in any order; calls
        report(key, value, worker_name, None) per result, or report(key, None, None, error) for a job that
        failed twice (the second time on another worker, when there is one). Ctrl-C stops every job."""
        import distributed
        client = self.client
        try:
            futures = {client.submit(_task, fn, item, self.stop_name, pure=False): (key, item, 0)
                       for key, item in items}
            pending = distributed.as_completed(list(futures))
            for fut in pending:
                key, item, tries = futures.pop(fut)
                r = fut.result()
                if "error" not in r:
                    report(key, r["value"], r["name"], None)
                    continue
                others = [w for w in client.scheduler_info()["workers"] if w != r["worker"]]
                if tries == 0 and others:
                    print(f"{tool}: {r['error']} on {r['worker']}; retrying on another worker", file=sys.stderr,
                          flush=True)
                    retry = client.submit(_task, fn, item, self.stop_name, pure=False, workers=others,
                                          allow_other_workers=False)
                    futures[retry] = (key, item, 1)
                    pending.add(retry)
                else:
                    report(key, None, None, f"{r['error']} (on {r['worker']})")
        except KeyboardInterrupt:
            print(f"{tool}: stopping every job", file=sys.stderr, flush=True)
            self.stop.set()
            time.sleep(2.0)
            raise
