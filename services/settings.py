"""Settings shared by every service, read from the environment (``SMMP_*``) and CLI flags.

Files a run writes go under the user's data and cache directories (platformdirs), never into
the installed package: ``SMMP_DATA_DIR`` (goals, recordings) and ``SMMP_CACHE_DIR`` (the
MPC's compiled linearization) override them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import platformdirs
from pydantic import Field, SecretStr
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = [
    "DEFAULT_ROUTER",
    "BusSettings",
    "ServiceSettings",
    "default_cache_dir",
    "default_data_dir",
]

DEFAULT_ROUTER = "tcp/127.0.0.1:7447"
APP_NAME = "smmp"


def default_data_dir() -> Path:
    """Where goals and recordings live unless ``SMMP_DATA_DIR`` says otherwise."""
    return platformdirs.user_data_path(APP_NAME)


def default_cache_dir() -> Path:
    """Where rebuildable artefacts live unless ``SMMP_CACHE_DIR`` says otherwise."""
    return platformdirs.user_cache_path(APP_NAME)


class BusSettings(BaseSettings):
    """How a process joins the Zenoh bus. Env: ``SMMP_ZENOH_MODE``, ``SMMP_ZENOH_CONNECT``..."""

    model_config = SettingsConfigDict(env_prefix="SMMP_ZENOH_", extra="ignore")

    mode: Literal["client", "peer", "router"] = "client"
    connect: list[str] = Field(default_factory=lambda: [DEFAULT_ROUTER])
    listen: list[str] = Field(default_factory=list)
    root: str = Field(default="smmp", pattern=r"^[A-Za-z0-9_-]+$")
    multicast_scouting: bool = False
    close_timeout: float = Field(default=3.0, gt=0, description="s; close never waits longer")
    # Zenoh's user/password authentication: a router with a credentials file admits only the
    # sessions that present a user and password listed there (one "user:password" per line)
    user: str | None = Field(default=None, description="SMMP_ZENOH_USER")
    password: SecretStr | None = Field(default=None, description="SMMP_ZENOH_PASSWORD")
    credentials_file: Path | None = Field(
        default=None, description="router only: SMMP_ZENOH_CREDENTIALS_FILE"
    )


class ServiceSettings(BaseSettings):
    """What every service knows about the run. Env: ``SMMP_SCENE``, ``SMMP_CLOCK``..."""

    model_config = SettingsConfigDict(env_prefix="SMMP_", extra="ignore")

    scene: str = Field(default="household", description="a scene's name or a YAML file's path")
    clock: Literal["lockstep", "realtime"] = "lockstep"
    log_level: str = "INFO"
    data_dir: Path = Field(default_factory=default_data_dir)
    cache_dir: Path = Field(default_factory=default_cache_dir)
    health_period: float = Field(default=1.0, gt=0, description="s between health reports")
    parent_pid: int | None = Field(
        default=None, description="the launcher's pid: the node stops when it is gone"
    )
    run_id: str | None = Field(
        default=None,
        description="one launcher run: a simulator restarted within it resumes its checkpoint",
    )
