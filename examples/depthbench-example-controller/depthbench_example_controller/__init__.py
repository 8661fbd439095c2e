"""An example depthbench plug-in: a PID pitch controller with a filtered derivative."""

from depthbench_example_controller.pidf import FilteredPID

__all__ = ["FilteredPID"]
