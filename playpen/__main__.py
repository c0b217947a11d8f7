"""``python -m playpen`` runs the command line."""

from playpen.cli import main

main()
