"""depthbench: depth-tracking guidance and pitch control benchmark for torpedo AUVs.

Public API (imported lazily so that plug-in modules can import
``bench.registry`` and ``bench.plugin`` without loading the engine)::

    from bench import run, simulate, compute_metrics, summarise
    bench.plot(traj)          # a matplotlib Figure (bench.plotting)
    bench.pivot(table)        # methods side by side (bench.tables)
    bench.export.save_mat("runs.mat", trajectory=traj, table=table)   # also save_hdf5
"""

from __future__ import annotations

__version__ = "0.1.0"
__all__ = ["compute_metrics", "pivot", "plot", "run", "simulate", "summarise"]


def __getattr__(name: str):
    if name == "run":
        from bench.api import run

        return run
    if name == "simulate":
        from bench.simulate import simulate

        return simulate
    if name in ("compute_metrics", "summarise"):
        from bench import metrics

        return getattr(metrics, name)
    if name == "plot":
        from bench.plotting import plot

        return plot
    if name == "export":
        import bench.export

        return bench.export
    if name == "pivot":
        from bench.tables import pivot

        return pivot
    raise AttributeError(f"module 'bench' has no attribute {name!r}")
