"""Studies on Dask: every variant of a study file as its own task.

``python -m spacetime.study STUDY.xml [--scheduler ADDRESS] [--workers N] [--resume]`` (what
``spacetime-tool study`` runs) and :func:`run_study` do the same:

- the study file is read strictly and every sweep checked against its setup before any task starts
  (``spacetime.load_study``);
- each variant runs as one Dask task (``run_variant``) on a LocalCluster of processes, one worker
  per core by default, or on a running scheduler (``--scheduler tcp://host:8786``). A task writes
  the variant's folder below the study's exactly as ``spacetime-tool`` writes a run, plus
  ``variant.json`` (its values, and once it has finished, its seconds);
- a task whose worker dies is run again on another (Dask's retries); its folder is then written
  afresh, and a finished variant's files are never touched again;
- ``--resume`` skips the variants whose folder holds a finished run of the same values;
- at the end ``study.csv`` (one row per variant) and ``study.html`` (study_report.py) are written,
  each atomically.

Why Dask and not a pool of our own: it runs the same tasks on a laptop and on a cluster
(dask-jobqueue, dask-kubernetes), with retries of lost tasks and a dashboard.
"""
import argparse
import csv
import io
import json
import logging
import math
import os
import sys
import time

from . import _spacetime

VARIANT_FILE = "variant.json"
WORKER_TIMEOUT_SECONDS = 120
CSV_COLUMNS = ["variant", "start", "status", "success", "objective", "iterations", "seconds", "verified",
               "residual_share", "folder"]


def _write_atomically(path, text):
    temporary = f"{path}.tmp{os.getpid()}"
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(temporary, path)


def _definition(variant):
    """What makes a variant itself: its values and its start (what --resume compares)."""
    return {"values": variant["values"], "start": variant["start"]}


def run_variant(study_file, variant, folder, start_from, libraries, threads, log_level="warn"):
    """One variant, in a Dask worker: the study's setup with the variant's values, run into
    `folder`. `start_from`: a solution.sto to start from, the previous variant's result (a
    continuation: its solution when it succeeded) or "". Returns {"folder", "success", "solution"}."""
    if isinstance(start_from, dict):
        start_from = start_from["solution"] if start_from["success"] else ""
    _spacetime.set_log_level(log_level)
    for library in libraries:
        _spacetime.load_library(library)
    started = time.perf_counter()
    study = _spacetime.load_study(study_file)  # each task reads the study itself: tasks stay small
    tool = study.variant_setup(variant["index"], folder, start_from or "")
    tool["num_threads"] = threads
    # The folder's earlier run of this same variant is the study's own, wherever the study's files
    # were then (a moved study folder names its old setup path): running it again replaces it.
    own = holds_this_variant(variant, folder)
    record = dict(_definition(variant), started_from=start_from or "")
    _write_atomically(os.path.join(folder, VARIANT_FILE), json.dumps(record, indent=2) + "\n")
    result = tool.run(folder, overwrite=own)
    record["seconds"] = time.perf_counter() - started
    _write_atomically(os.path.join(folder, VARIANT_FILE), json.dumps(record, indent=2) + "\n")
    return {"folder": folder, "success": result.success, "solution": os.path.join(folder, "solution.sto")}


def _record(folder):
    """The folder's variant.json, or None."""
    try:
        with open(os.path.join(folder, VARIANT_FILE)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _is_of(record, variant):
    """True when a variant.json record is of this variant (its values and start)."""
    return record is not None and {"values": record.get("values"), "start": record.get("start")} == _definition(variant)


def holds_this_variant(variant, folder):
    """True when `folder` holds a run, finished or not, of this variant."""
    return _is_of(_record(folder), variant)


def finished(variant, folder):
    """True when `folder` holds a finished run of this variant (its values, its summary.json)."""
    record = _record(folder)
    return _is_of(record, variant) and "seconds" in record and os.path.isfile(os.path.join(folder, "summary.json"))


def total_iterations(summary):
    """All the solver's iterations of a run: its mesh continuation's stages and every refinement
    round (the first of which is the solve on the setup's mesh), or its one solve."""
    rounds = summary.get("mesh_refinement") or []
    stages = summary.get("mesh_continuation") or []
    solves = sum(r.get("iterations", 0) for r in rounds) if rounds else summary.get("iterations", 0)
    return solves + sum(s.get("iterations", 0) for s in stages)


def variant_row(variant, folder):
    """The study.csv row of a variant, from its folder's files."""
    row = {"variant": variant["name"], "start": variant["start"] if variant["start"] >= 0 else "", "folder": folder}
    row.update(variant["values"])
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
        with open(os.path.join(folder, VARIANT_FILE)) as f:
            record = json.load(f)
    except (OSError, ValueError):
        row.update(status="not run", success=False)
        return row
    verification = summary.get("verification", {})
    row.update(status=summary.get("status", ""), success=summary.get("success", False),
               objective=repr(float(summary.get("objective", math.nan))), iterations=total_iterations(summary),
               seconds=f"{record.get('seconds', math.nan):.3f}",
               verified=verification.get("passed", "") if verification else "",
               residual_share=summary.get("physical_soundness", {}).get("max_unactuated_residual_share", ""))
    return row


def write_csv(path, rows, sweep_paths):
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=["variant", "start"] + sweep_paths + CSV_COLUMNS[2:], extrasaction="ignore")
    writer.writeheader()
    writer.writerows(rows)
    _write_atomically(path, buffer.getvalue())


def distinct_optima(rows, relative=1e-6):
    """The successful variants' objectives grouped where they agree to `relative`: [(objective, count)],
    best first."""
    values = sorted(float(r["objective"]) for r in rows if r.get("success") is True and r.get("objective"))
    groups = []
    for v in values:
        if groups and abs(v - groups[-1][0]) <= relative * max(1.0, abs(groups[-1][0])):
            groups[-1][1] += 1
        else:
            groups.append([v, 1])
    return [(v, n) for v, n in groups]


class _Progress:
    """Done, failed and running variants with an ETA: tqdm's bar when it is installed, else a line per change."""

    def __init__(self, total, skipped):
        self.done, self.failed, self.total = skipped, 0, total
        try:
            from tqdm import tqdm
            self.bar = tqdm(total=total, initial=skipped, unit="variant", file=sys.stderr, dynamic_ncols=True)
        except ImportError:
            self.bar = None

    def update(self, ok, running):
        self.done += 1
        self.failed += 0 if ok else 1
        if self.bar is not None:
            self.bar.set_postfix_str(f"failed {self.failed}, running {running}")
            self.bar.update(1)
        else:
            print(f"study: {self.done}/{self.total} done, {self.failed} failed, {running} running", file=sys.stderr)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def _client(scheduler, workers):
    """A Dask client: of the scheduler at `scheduler`, or of a LocalCluster of `workers` processes."""
    from dask.distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler), None
    try:
        import bokeh  # noqa: F401  (the dashboard needs it)
        dashboard = ":0"
    except ImportError:
        dashboard = None
    # Dask's nanny starts its workers with MALLOC_TRIM_THRESHOLD_=65536, so that glibc hands freed
    # memory back at once; a solve, whose temporaries come and go every iteration, then runs about
    # 15% slower (Tests/Benchmarks/RESULTS.md). These workers run whole solves, whose memory goes
    # with them, so they keep glibc's own threshold.
    import dask
    environ = {k: v for k, v in dask.config.get("distributed.nanny.pre-spawn-environ", {}).items()
               if k != "MALLOC_TRIM_THRESHOLD_"}
    with dask.config.set({"distributed.nanny.pre-spawn-environ": environ}):
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=dashboard, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def run_study(study_file, scheduler=None, workers=None, resume=False, libraries=(), progress=True, log_level="warn"):
    """Runs every variant of a study on Dask; returns {"rows", "csv", "html", "optima", "seconds"}.

    Raises spacetime.InputError for a bad study file (before any task starts), and the first
    error a task raised (a variant whose setup cannot be built; a failed solve is a row, not an
    error) after the other tasks have finished. Ctrl-C while the tasks run cancels the rest, writes
    study.csv and study.html of the variants that finished, then raises StudyInterrupted."""
    from dask.distributed import as_completed
    study_file = os.path.abspath(study_file)
    for library in libraries:
        _spacetime.load_library(library)
    study = _spacetime.load_study(study_file)
    variants = study.variants
    root = study.resolved_results_directory
    os.makedirs(root, exist_ok=True)
    threads = study["threads_per_variant"]
    folders = [os.path.join(root, v["name"]) for v in variants]
    todo = [v for v, folder in zip(variants, folders) if not (resume and finished(v, folder))]
    started = time.perf_counter()
    errors = []
    interrupted = False
    if todo:
        client, cluster = _client(scheduler, workers)
        try:
            # Dask waits for workers without end; a cluster that cannot start one is an error here.
            client.wait_for_workers(1, timeout=WORKER_TIMEOUT_SECONDS)
            futures = {}
            for v in todo:  # in order, so a continuation's previous variant is submitted first
                start_from = ""
                if v["previous"] >= 0:  # Dask passes the previous task's result; a finished one's file
                    start_from = futures.get(v["previous"], _finished_solution(folders[v["previous"]]))
                futures[v["index"]] = client.submit(run_variant, study_file, v, folders[v["index"]],
                                                    start_from, list(libraries), threads, log_level,
                                                    key=f"{os.path.basename(root)}-{v['name']}-{time.time_ns()}",
                                                    pure=False)
            bar = _Progress(len(variants), len(variants) - len(todo)) if progress else None
            try:
                for future in as_completed(list(futures.values())):
                    ok = future.status == "finished" and future.result()["success"]
                    if future.status != "finished":
                        errors.append(future.exception())
                    if bar:
                        running = sum(len(keys) for keys in client.processing().values())
                        bar.update(ok, min(running, sum(client.nthreads().values())))
            except KeyboardInterrupt:
                # Each variant writes its folder whole at its end; the ones that finished are listed below.
                interrupted = True
            if bar:
                bar.close()
        finally:
            _close_quietly(client, cluster, interrupted)
    rows = [variant_row(v, folder) for v, folder in zip(variants, folders)]
    sweep_paths = list(variants[0]["values"].keys()) if variants else []
    csv_path = os.path.join(root, "study.csv")
    write_csv(csv_path, rows, sweep_paths)
    from .study_report import write_study_report
    html_path = write_study_report(study_file, root, rows, sweep_paths, distinct_optima(rows))
    if interrupted:
        raise StudyInterrupted(csv_path, sum(1 for r in rows if r["status"] != "not run"), len(rows))
    if errors:
        raise errors[0]
    return {"rows": rows, "csv": csv_path, "html": html_path, "optima": distinct_optima(rows),
            "seconds": time.perf_counter() - started}


class StudyInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped a study: the variants that finished are kept, and study.csv (at `.csv`) lists
    every variant, "not run" for the rest; --resume runs those."""

    def __init__(self, csv_path, finished, total):
        super().__init__(f"interrupted with {finished} of {total} variants finished")
        self.csv, self.finished, self.total = csv_path, finished, total


def _close_quietly(client, cluster, interrupted):
    """Closes the client and its LocalCluster; after Ctrl-C, whose signal may have reached the
    workers too, their shutdown's complaints are not the study's."""
    try:
        client.close()
        if cluster is not None:
            cluster.close()
    except Exception:
        if not interrupted:
            raise


def _finished_solution(folder):
    """A finished variant's solution.sto when its solve succeeded (what a continuation starts from), else ""."""
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            return os.path.join(folder, "solution.sto") if json.load(f).get("success") else ""
    except (OSError, ValueError):
        return ""


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m spacetime.study",
                                     description="Run a study file's variants as tasks on Dask; write study.csv "
                                                 "and study.html into the study's results folder.")
    parser.add_argument("study_file")
    parser.add_argument("--scheduler", help="a running Dask scheduler's address (default: a LocalCluster here)")
    parser.add_argument("--workers", type=int, help="the LocalCluster's worker processes (default: one per core)")
    parser.add_argument("--resume", action="store_true", help="skip the variants whose results are complete")
    parser.add_argument("--library", action="append", default=[], help="a plugin library to load (repeatable)")
    parser.add_argument("--log-level", default="warn", help="the log level of the variants' runs (default warn)")
    args = parser.parse_args(argv)
    _spacetime.set_log_level(args.log_level)
    try:
        out = run_study(args.study_file, args.scheduler, args.workers, args.resume, args.library,
                        log_level=args.log_level)
    except _spacetime.InputError as e:
        print(e, file=sys.stderr)
        return 2
    except StudyInterrupted as e:
        print(f"study: interrupted; {e.finished} of {e.total} variants finished and are kept, listed in {e.csv} "
              "(--resume runs the rest)", file=sys.stderr)
        return 130
    except KeyboardInterrupt:  # while the cluster started or the tasks were submitted
        print("study: interrupted while starting; --resume runs the variants not finished", file=sys.stderr)
        return 130
    except Exception as e:  # a task's error: its variant could not be built or run
        print(f"error: {e}", file=sys.stderr)
        return 3
    rows = out["rows"]
    failed = sum(1 for r in rows if r.get("success") is not True)
    print(f"study: {len(rows)} variants in {out['seconds']:.1f} s, {failed} without success")
    for objective, count in out["optima"]:
        print(f"  optimum {objective:.10g}: {count} variant{'s' if count != 1 else ''}")
    print(f"study.csv: {out['csv']}\nstudy.html: {out['html']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
