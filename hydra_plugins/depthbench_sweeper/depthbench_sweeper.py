"""The basic sweeper, composing each job's configuration once instead of twice.

Hydra's ``BasicSweeper`` composes every job's configuration twice: once to
validate the batch before any job starts (so that a bad override fails before
anything runs), and again when the launcher runs the job.  Composition costs
about 0.1 s per depthbench job, as much as simulating 10 seeds of the 120 s
scenario.  :class:`DepthbenchSweeper` keeps the validation up front, with the
same errors, and hands the configurations it composed to the launcher instead
of composing them again (a launcher's worker processes get them with each job:
:class:`PrecomposedConfigLoader`).  Everything else (the cartesian product of the sweep,
``params``, ``max_batch_size``, the configured launcher) is the basic
sweeper's.  Its configuration is ``conf/hydra/sweeper/depthbench.yaml``,
selected in ``conf/config.yaml``.

On top of the basic sweeper, it checks every job's configuration with
:func:`bench.api.check_config` before the first job starts (a usage
error stops the sweep with nothing run, and removes the sweep folder if the
sweep made it and it holds nothing else), writes the list of the sweep's jobs
to ``jobs.json`` (so that aggregation reads only this sweep's jobs), and shows
a progress bar of finished jobs when stderr is a terminal.  These work with
any launcher: the progress counts the jobs' completion markers
(:mod:`bench.jobstore`) in the sweep folder.

This module imports only Hydra and OmegaConf at import time: Hydra imports
every plug-in module whenever it starts.
"""

from __future__ import annotations

import contextlib
import json
import logging
import pickle
import shutil
import sys
import threading
import time
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
from hydra.core.config_loader import ConfigLoader
from hydra.core.object_type import ObjectType
from hydra.errors import ConfigCompositionException
from hydra.types import HydraContext, RunMode, TaskFunction
from omegaconf import DictConfig


class PrecomposedConfigLoader(ConfigLoader):
    """A config loader that serves job configurations composed ahead of time, each once.

    :meth:`compose` composes a job's configuration with the wrapped loader and
    keeps it; the next :meth:`load_sweep_config` with the same master
    configuration and overrides returns that object (it is not composed
    again, and not shared: a second request composes afresh).  Everything
    else is delegated to the wrapped loader.

    A launcher that runs jobs in other processes (joblib) pickles the loader
    with each job: the copy carries the configurations not handed out yet,
    pickled once, up to :attr:`SHIP_LIMIT` bytes in all, and a worker takes
    its job's from there instead of composing it again (a larger batch is
    composed in the workers, as Hydra does).
    """

    SHIP_LIMIT = 4 * 2**20
    """Bytes of pickled configurations a pickled loader carries at most (each job's copy carries
    them all: 4 MiB is about 150 depthbench configurations of 28 kB)."""

    def __init__(self, loader: ConfigLoader) -> None:
        self.loader = loader
        self._master: DictConfig | None = None
        self._ready: dict[tuple[str, ...], list[DictConfig]] = {}
        self._shipped: dict[tuple[str, ...], list[bytes]] = {}  # in a pickled copy: what it carries
        self._blobs: dict[tuple[str, ...], list[bytes]] | None = None  # _ready pickled, until it changes

    def compose(self, master_config: DictConfig, overrides: Sequence[str]) -> DictConfig:
        """Compose one job's configuration (raising as Hydra does) and keep it for the launcher."""
        cfg = self.loader.load_sweep_config(master_config=master_config, sweep_overrides=list(overrides))
        if master_config is not self._master:
            self._ready.clear()
            self._master = master_config
        self._ready.setdefault(tuple(overrides), []).append(cfg)
        self._blobs = None
        return cfg

    def clear(self) -> None:
        """Forget the configurations not handed out yet."""
        self._ready.clear()
        self._blobs = None

    def pending(self) -> int:
        """How many composed configurations wait for the launcher."""
        return sum(len(v) for v in self._ready.values())

    def load_sweep_config(self, master_config: DictConfig, sweep_overrides: list[str]) -> DictConfig:
        key = tuple(sweep_overrides)
        ready = self._ready.get(key)
        if ready and master_config is self._master:
            self._blobs = None
            cfg = ready.pop(0)
            if not ready:
                del self._ready[key]
            return cfg
        shipped = self._shipped.get(key)
        if shipped:  # a worker's copy: composed by the sweep that pickled it, for this master config
            return pickle.loads(shipped.pop(0))
        return self.loader.load_sweep_config(master_config=master_config, sweep_overrides=sweep_overrides)

    # the rest of the interface: delegated
    def load_configuration(self, config_name: str | None, overrides: list[str], run_mode: RunMode,
                           from_shell: bool = True, validate_sweep_overrides: bool = True) -> DictConfig:
        return self.loader.load_configuration(config_name=config_name, overrides=overrides,
                                              run_mode=run_mode, from_shell=from_shell,
                                              validate_sweep_overrides=validate_sweep_overrides)

    def get_search_path(self) -> Any:
        return self.loader.get_search_path()

    def get_sources(self) -> Any:
        return self.loader.get_sources()

    def list_groups(self, parent_name: str) -> list[str]:
        return self.loader.list_groups(parent_name)

    def get_group_options(self, group_name: str, results_filter: ObjectType | None = ObjectType.CONFIG,
                          config_name: str | None = None, overrides: list[str] | None = None) -> list[str]:
        return self.loader.get_group_options(group_name, results_filter=results_filter,
                                             config_name=config_name, overrides=overrides)

    def compute_defaults_list(self, config_name: str | None, overrides: list[str], run_mode: RunMode) -> Any:
        return self.loader.compute_defaults_list(config_name, overrides, run_mode)

    def __getstate__(self) -> dict[str, Any]:
        # a launcher that runs jobs in other processes pickles its context (once per job)
        if self._blobs is None:
            self._blobs = {k: [pickle.dumps(c) for c in v] for k, v in self._ready.items()}
            if sum(len(b) for v in self._blobs.values() for b in v) > self.SHIP_LIMIT:
                self._blobs = {}  # too many to carry with every job: the workers compose them
        return {"loader": self.loader, "_master": None, "_ready": {}, "_shipped": self._blobs,
                "_blobs": {}}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)

    def __getattr__(self, name: str) -> Any:  # attributes of the concrete loader (e.g. its repository)
        if name == "loader":  # not set yet
            raise AttributeError(name)
        return getattr(self.loader, name)


class DepthbenchSweeper(BasicSweeper):
    """Hydra's basic sweeper, composing each job's configuration once (see the module docstring)."""

    def __init__(self, max_batch_size: int | None = None, params: dict[str, str] | None = None) -> None:
        super().__init__(max_batch_size=max_batch_size, params=params)
        self.precomposed: PrecomposedConfigLoader | None = None
        self.jobs: list[list[str]] = []
        self.labels: list[str] = []

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig) -> None:
        self.precomposed = PrecomposedConfigLoader(hydra_context.config_loader)
        context = HydraContext(config_loader=self.precomposed, callbacks=hydra_context.callbacks)
        super().setup(hydra_context=context, task_function=task_function, config=config)

    def sweep(self, arguments: list[str]) -> Any:
        """The basic sweeper's sweep, with a progress bar; a refused sweep leaves no folder behind."""
        assert self.config is not None
        sweep_dir = Path(self.config.hydra.sweep.dir).absolute()
        created = [p for p in (sweep_dir, *sweep_dir.parents) if not p.exists()]  # by this sweep, if any
        self.jobs, self.labels = [], []
        progress = JobProgress(sweep_dir, self)
        try:
            from bench.config_check import ConfigError, check_launcher, check_output_folder
            from bench.jobstore import SweepLocked, lock_sweep

            check_output_folder(sweep_dir, "hydra.sweep.dir")  # before Hydra creates it
            check_output_folder(self.config.get("results_dir", "results"), "results_dir")
            check_launcher(self.config.hydra.launcher)
            try:
                lock_sweep(sweep_dir)  # released by the aggregation (bench.callbacks) or at exit
            except SweepLocked as exc:
                raise ConfigError(f"hydra.sweep.dir={sweep_dir}: {exc}") from None
            self._check_same_sweep(self._planned_jobs(arguments))  # before Hydra rewrites multirun.yaml
            with progress, launch_logging(int(self.config.get("verbose", 0))):
                return super().sweep(arguments)
        except KeyboardInterrupt as exc:
            exc.sweep_dir = str(sweep_dir)  # the resume hint of bench.app.main
            _unlock(sweep_dir)
            raise
        except Exception as exc:
            from bench.config_check import ConfigError
            from bench.jobstore import LOCK_FILE

            _unlock(sweep_dir)
            if isinstance(exc, (ConfigError, ConfigCompositionException)) and created:
                _remove_if_only(sweep_dir, {"multirun.yaml", LOCK_FILE})
                for parent in created[1:]:  # empty folders made on the way (e.g. results/multirun)
                    with contextlib.suppress(OSError):
                        parent.rmdir()
            raise

    def validate_batch_is_legal(self, batch: Sequence[Sequence[str]]) -> None:
        """Compose and check every job of the batch before any runs, and keep the configurations.

        Composition errors are Hydra's; a job whose configuration is refused by
        :func:`bench.api.check_config` raises its ``ConfigError``,
        naming the job.
        """
        from bench.api import check_config
        from bench.config_check import ConfigError

        assert self.precomposed is not None and self.config is not None
        self.precomposed.clear()
        first = len(self.jobs)
        with warnings.catch_warnings(record=True) as caught:  # shown once the whole batch is valid
            warnings.simplefilter("always")
            for overrides in batch:
                cfg = self.precomposed.compose(self.config, overrides)
                try:
                    check_config(cfg)
                except ConfigError as exc:
                    job = " ".join(overrides) or "(no overrides)"
                    raise ConfigError(f"{exc} [job {len(self.jobs)}: {job}]") from exc
                self.jobs.append(list(overrides))
                self.labels.append(cfg.hydra.job.override_dirname or "default")
        self.labels = unique_labels(self.jobs, self.labels, first)
        for w in {(str(w.message), w.category, w.filename, w.lineno): w for w in caught}.values():
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
        self._write_jobs()

    def _planned_jobs(self, arguments: list[str]) -> list[list[str]]:
        """Every job's overrides, as the basic sweeper will split ``arguments`` (all batches)."""
        from hydra.core.override_parser.overrides_parser import OverridesParser

        assert self.hydra_context is not None
        parser = OverridesParser.create(config_loader=self.hydra_context.config_loader)
        overrides = parser.parse_overrides([*self._parse_config(), *arguments])
        return [list(o) for b in self.split_arguments(overrides, None) for o in b]

    def _check_same_sweep(self, planned: list[list[str]]) -> None:
        """Refuse a sweep folder holding the jobs of another sweep definition, unless ``force=true``.

        The definition is the list of jobs (each one's overrides) of the sweep's
        ``jobs.json``; the same list resumes (finished jobs are reused).
        """
        from bench.config_check import ConfigError
        from bench.jobstore import JOBS_FILE, sweep_job_list

        assert self.config is not None
        sweep_dir = Path(self.config.hydra.sweep.dir)
        recorded = sweep_job_list(sweep_dir)
        if recorded is None or recorded == planned or self.config.get("force", False) is True:
            return
        example = " ".join(recorded[0]) if recorded else "(none)"
        raise ConfigError(f"hydra.sweep.dir={sweep_dir} holds the jobs of another sweep ({len(recorded)} "
                          f"jobs in its {JOBS_FILE}, job 0: {example}); give another folder, or force=true "
                          "to replace them")

    def total_jobs(self) -> int:
        """Number of jobs of the whole sweep (known once the sweep has split its arguments)."""
        return sum(len(b) for b in self.overrides or [])

    def _write_jobs(self) -> None:
        """``jobs.json`` in the sweep folder: each job's number and overrides, so far."""
        from bench.jobstore import JOBS_FILE
        from bench.results import write_text

        assert self.config is not None
        sweep_dir = Path(self.config.hydra.sweep.dir)
        jobs = [{"num": i, "overrides": o, "label": label}
                for i, (o, label) in enumerate(zip(self.jobs, self.labels, strict=True))]
        write_text(sweep_dir / JOBS_FILE, json.dumps(jobs, indent=2) + "\n")


@contextlib.contextmanager
def launch_logging(verbose: int):
    """Below ``verbose=2``, the launchers' per-job lines ("Launching 48 jobs", "#0 : ...") are not shown."""
    names = ("hydra", "hydra_plugins")
    levels = {n: logging.getLogger(n).level for n in names}
    if verbose < 2:
        for n in names:
            logging.getLogger(n).setLevel(logging.WARNING)
    try:
        yield
    finally:
        for n, level in levels.items():
            logging.getLogger(n).setLevel(level)


def unique_labels(jobs: Sequence[Sequence[str]], labels: Sequence[str], first: int) -> list[str]:
    """The labels of jobs ``first:``, made unique within the sweep (earlier jobs keep theirs).

    A job's label is Hydra's ``override_dirname`` (``default`` when empty).  Jobs
    sharing one (``-m seeds=2,3``: ``seeds`` is excluded from it) get the overrides
    that tell them apart (``seeds=2``, ``seeds=3``); jobs still alike
    (``-m guidance.tf=6,6``) get their job number (``guidance.tf=6#1``).
    """
    out = list(labels)
    for i in range(first, len(jobs)):
        others = [j for j in range(len(jobs)) if j != i and labels[j] == labels[i]]
        if others:
            extra = ",".join(sorted(o for o in jobs[i] if any(o not in jobs[j] for j in others)))
            out[i] = extra if labels[i] == "default" and extra else ",".join(filter(None, [labels[i], extra]))
    candidates = list(out)
    for i in range(first, len(jobs)):
        if candidates.count(candidates[i]) > 1:
            out[i] = f"{candidates[i]}#{i}"
    return out


def _unlock(sweep_dir: Path) -> None:
    from bench.jobstore import unlock_sweep

    unlock_sweep(sweep_dir)


def _remove_if_only(folder: Path, names: set[str]) -> None:
    """Remove ``folder`` if it holds nothing but files named in ``names``."""
    with contextlib.suppress(OSError):
        if all(p.name in names and p.is_file() for p in folder.iterdir()):
            shutil.rmtree(folder)


class JobProgress:
    """A tqdm bar of the sweep's finished jobs (their completion markers), on an interactive stderr only.

    It polls the sweep folder in a background thread, so it counts jobs run
    by any launcher (in this process, local worker processes or a cluster):
    a job counts once its marker was written during this sweep (a cached job
    touches its marker).
    Silent when stderr is not a terminal (CI, pipes) or tqdm is missing.
    """

    POLL = 0.5
    """Seconds between two looks at the sweep folder."""

    def __init__(self, sweep_dir: Path, sweeper: DepthbenchSweeper) -> None:
        self.sweep_dir = sweep_dir
        self.sweeper = sweeper
        self.start = time.time()  # markers written (or confirmed, if cached) from now on count
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def __enter__(self) -> JobProgress:
        if sys.stderr.isatty():
            try:  # imported here, not in the thread: the sweep's own imports may hold the import lock
                from tqdm import tqdm
            except ImportError:
                return self
            from bench.jobstore import MARKER

            self._thread = threading.Thread(target=self._run, args=(tqdm, MARKER), daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5)

    def _run(self, tqdm: Any, marker: str) -> None:
        bar = tqdm(total=0, desc="sweep", unit="job", file=sys.stderr, leave=True)
        try:
            while True:
                stopping = self._stop.wait(self.POLL)
                total = self.sweeper.total_jobs()
                done = sum(1 for i in range(total) if self._done(self.sweep_dir / str(i) / marker))
                if total != bar.total:
                    bar.total = total
                bar.n = done
                bar.refresh()
                if stopping:
                    break
        finally:
            bar.close()

    def _done(self, marker: Path) -> bool:
        """Whether this job's marker was written or confirmed during this sweep."""
        try:
            return marker.stat().st_mtime >= self.start
        except OSError:
            return False
