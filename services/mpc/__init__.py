"""The mpc service."""
