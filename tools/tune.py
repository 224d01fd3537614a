#!/usr/bin/env python3
"""tools/tune.py: fs_tune (PSO over the marking weights) with each generation's particles as Dask tasks.

  tools/tune.py [--workers [N] | --scheduler tcp://HOST:PORT [--project-dir DIR]] [--task-timeout S]
                [fs_tune options, e.g. --scenarios 40 --particles 12 --iterations 12 --seed 1 --out FILE]

Without --workers/--scheduler this is fs_tune itself (one process, its threads). With them fs_tune runs here
and hands every generation to this script (fs_tune --batch-fds); each particle is one task, `fs_tune ...
--evaluate W1,...,W5` on a worker of a local cluster of N processes (--workers, default one per core) or of a
running cluster (--scheduler; every worker with the project built at the same path or at --project-dir). The
objectives come back as fs_tune printed them, so the run equals the one-process run for the same seed. A task
that fails or runs past --task-timeout is retried once on another worker; then the tuning stops with its error.
The held-out comparison at the end runs here (fs_tune --threads).
"""
import argparse
import os
import subprocess
import sys

import dask_jobs
from dask_jobs import run_process

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fs_tune_path(project_dir):
    return os.path.join(os.environ.get("FS_BIN") or os.path.join(project_dir, "build", "bin"), "fs_tune")


def particle_job(job, stop):
    """One particle on a Dask worker: fs_tune --evaluate prints its objective."""
    project_dir, args, timeout, index = job
    out = run_process([fs_tune_path(project_dir)] + args, timeout, stop, f"particle {index}")
    return out.strip().splitlines()[-1]


def serve(cluster, requests, replies, project_dir, timeout):
    """Answers fs_tune's generations (see fs/assign/pso_pipe.h) until it closes its end."""
    for header in requests:
        _, generation, count = header.split()
        jobs = [(i, (project_dir, requests.readline().split(), timeout, i)) for i in range(int(count))]
        values, errors, where = {}, [], {}

        def report(i, value, worker, error):
            if error:
                errors.append(f"particle {i}: {error}")
                return
            values[i] = value
            where[worker] = where.get(worker, 0) + 1
        cluster.run(particle_job, jobs, report, "tune")
        print(f"tune.py: generation {generation}: {len(values)} particles on "
              + ", ".join(f"{w}: {n}" for w, n in sorted(where.items())), flush=True)
        for i in range(int(count)):
            replies.write(f"{values[i]}\n" if i in values else f"error {errors[0]}\n")
        replies.flush()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False,
                                 epilog="Every other option goes to fs_tune (fs_tune --help).")
    dask_jobs.add_arguments(ap, "particle")
    ap.add_argument("--task-timeout", type=float, default=3600, help="seconds before a particle counts as hung")
    a, fs_tune_args = ap.parse_known_args()
    dask_jobs.check_arguments(ap, a)
    if a.task_timeout <= 0:
        ap.error("--task-timeout must be > 0")
    for bad in ("--batch-fds", "--evaluate"):
        if any(x == bad or x.startswith(bad + "=") for x in fs_tune_args):
            ap.error(f"{bad} is tune.py's to set")
    fs_tune = fs_tune_path(ROOT)
    if not os.access(fs_tune, os.X_OK):
        sys.exit(f"tune: {fs_tune} not built (cmake --build build)")
    if not (a.workers or a.scheduler):
        os.execv(fs_tune, [fs_tune] + fs_tune_args)
    dask_jobs.ensure_distributed(__file__, "tune")
    to_driver_r, to_driver_w = os.pipe()
    to_tune_r, to_tune_w = os.pipe()
    with dask_jobs.Cluster(a.workers, a.scheduler) as cluster:
        proc = subprocess.Popen([fs_tune] + fs_tune_args + ["--batch-fds", f"{to_driver_w},{to_tune_r}"],
                                pass_fds=(to_driver_w, to_tune_r))
        os.close(to_driver_w)
        os.close(to_tune_r)
        try:
            with os.fdopen(to_driver_r) as requests, os.fdopen(to_tune_w, "w") as replies:
                serve(cluster, requests, replies, a.project_dir or ROOT, a.task_timeout)
        except BrokenPipeError:
            pass  # fs_tune stopped; its error is on its stderr
        except BaseException:
            proc.terminate()
            raise
        return proc.wait()


if __name__ == "__main__":
    sys.exit(main())
