"""Base class of every message that crosses the bus or the REST API.

Each message model carries a schema name and an integer version. On the bus the pair rides in
the payload's encoding (``application/json;<name>/<version>``), so a subscriber can tell what a
payload claims to be before it validates it.
"""

from __future__ import annotations

from typing import Any, ClassVar

from pydantic import BaseModel, ConfigDict

from schemas.limits import MAX_STRING

__all__ = ["Message"]


class Message(BaseModel):
    """A versioned, strict message: unknown fields are refused, not dropped, no number is NaN
    or infinite (JSON parsers accept both; one NaN applied once poisons a state), and no
    string, list or dict is larger than its bound in :mod:`schemas.limits`."""

    model_config = ConfigDict(
        extra="forbid",
        frozen=False,
        populate_by_name=True,
        allow_inf_nan=False,
        str_max_length=MAX_STRING,  # lists and dicts are bounded field by field (limits.py)
    )

    schema_name: ClassVar[str] = "smmp.Message"
    schema_version: ClassVar[int] = 1

    @classmethod
    def schema_id(cls) -> str:
        """``<name>/<version>``, the suffix of the bus encoding."""
        return f"{cls.schema_name}/{cls.schema_version}"

    def to_json_bytes(self) -> bytes:
        return self.model_dump_json().encode()

    @classmethod
    def json_schema(cls) -> dict[str, Any]:
        schema = cls.model_json_schema()
        schema["$id"] = f"urn:smmp:{cls.schema_id()}"
        schema["x-schema-name"] = cls.schema_name
        schema["x-schema-version"] = cls.schema_version
        return schema
