"""``python -m bench`` runs the Hydra app, like the ``depthbench`` command."""

from bench.app import main

main()
