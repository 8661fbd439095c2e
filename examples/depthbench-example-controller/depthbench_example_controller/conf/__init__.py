"""Hydra configs of the example plug-in (entry point ``depthbench.conf``): ``controller/pidf.yaml``."""
