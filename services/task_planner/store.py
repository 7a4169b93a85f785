"""Goals on disk: one JSON file per goal, written atomically, so that goals survive a restart
of the task planner."""

from __future__ import annotations

import os
from pathlib import Path

from schemas import GoalStatus

__all__ = ["GoalStore"]


class GoalStore:
    def __init__(self, directory: Path) -> None:
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)

    def save(self, status: GoalStatus) -> None:
        path = self.directory / f"{status.id}.json"
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(status.model_dump_json(indent=1))
        os.replace(tmp, path)  # atomic: a crash leaves the old file or the new, never half

    def load_all(self) -> list[GoalStatus]:
        goals = []
        for path in sorted(self.directory.glob("*.json")):
            try:
                goals.append(GoalStatus.model_validate_json(path.read_text()))
            except ValueError:
                path.rename(path.with_suffix(".corrupt"))
        return sorted(goals, key=lambda g: g.created)
