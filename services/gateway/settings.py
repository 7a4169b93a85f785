"""Gateway settings from the environment: ``SMMP_GATEWAY_HOST``, ``_PORT``, ``_TOKEN``..."""

from __future__ import annotations

import ipaddress

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["LOOPBACK_NAMES", "GatewaySettings"]

LOOPBACK_NAMES = ("127.0.0.1", "localhost", "[::1]")


class GatewaySettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="SMMP_GATEWAY_", extra="ignore")

    host: str = "127.0.0.1"
    port: int = Field(default=8080, ge=1, le=65535)
    token: str | None = Field(default=None, description="bearer token, required off loopback")
    max_body_bytes: int = Field(
        default=64 * 1024, ge=1024, description="a larger request body is a 413, never parsed"
    )
    allowed_hosts: list[str] = Field(
        default_factory=list,
        description="Host names the gateway answers to besides loopback's (DNS rebinding: a "
        "page of another site that resolves to this machine sends its own name); off loopback "
        "every name is answered, the token guards it",
    )
    allowed_origins: list[str] = Field(
        default_factory=list,
        description="Origins (scheme://host:port) besides the gateway's own that may mutate",
    )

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
