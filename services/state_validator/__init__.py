"""The state_validator service."""
