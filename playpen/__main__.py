"""``python -m playpen`` runs the command line."""

from playpen.launch import main

main()
