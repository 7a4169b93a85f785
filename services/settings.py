"""Settings shared by every service, read from the environment (``SMMP_*``) and CLI flags."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["DEFAULT_ROUTER", "REPO_ROOT", "BusSettings", "ServiceSettings"]

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_ROUTER = "tcp/127.0.0.1:7447"


class BusSettings(BaseSettings):
    """How a process joins the Zenoh bus. Env: ``SMMP_ZENOH_MODE``, ``SMMP_ZENOH_CONNECT``..."""

    model_config = SettingsConfigDict(env_prefix="SMMP_ZENOH_", extra="ignore")

    mode: Literal["client", "peer", "router"] = "client"
    connect: list[str] = Field(default_factory=lambda: [DEFAULT_ROUTER])
    listen: list[str] = Field(default_factory=list)
    root: str = Field(default="smmp", pattern=r"^[A-Za-z0-9_-]+$")
    multicast_scouting: bool = False
    close_timeout: float = Field(default=3.0, gt=0, description="s; close never waits longer")


class ServiceSettings(BaseSettings):
    """What every service knows about the run. Env: ``SMMP_SCENE``, ``SMMP_CLOCK``..."""

    model_config = SettingsConfigDict(env_prefix="SMMP_", extra="ignore")

    scene: str = "household"
    clock: Literal["lockstep", "realtime"] = "lockstep"
    log_level: str = "INFO"
    data_dir: Path = Field(default=REPO_ROOT / ".data")
    health_period: float = Field(default=1.0, gt=0, description="s between health reports")
