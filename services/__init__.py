"""The services of the system, each ``python -m services.<name>``, and their shared core."""
