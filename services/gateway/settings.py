"""Gateway settings from the environment: ``SMMP_GATEWAY_HOST``, ``_PORT``, ``_TOKEN``."""

from __future__ import annotations

import ipaddress

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["GatewaySettings"]


class GatewaySettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="SMMP_GATEWAY_", extra="ignore")

    host: str = "127.0.0.1"
    port: int = Field(default=8080, ge=1, le=65535)
    token: str | None = Field(default=None, description="bearer token for mutating endpoints")

    @property
    def loopback(self) -> bool:
        if self.host == "localhost":
            return True
        try:
            return ipaddress.ip_address(self.host).is_loopback
        except ValueError:
            return False

    @property
    def requires_token(self) -> bool:
        """Bound beyond loopback, whoever can reach it could move the robot: ask a token."""
        return not self.loopback
