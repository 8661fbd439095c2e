"""``python -m bench.claims``: same as ``depthbench-claims``."""

from bench.claims.cli import cli

cli()
