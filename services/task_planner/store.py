"""Goals on disk: one JSON file per goal, so that goals survive a restart of the task planner.

A write is durable when ``save`` returns: the new file is written beside the old one, fsynced,
renamed over it and the directory fsynced (a power cut leaves the old file or the new, never
an empty one). A write that cannot be made (a full disk, a read-only directory) raises
:class:`StoreError` and leaves the old file as it was. One task planner at a time: the store
holds a lock on its directory, waiting up to ``lock_wait`` seconds for it (a predecessor
still exiting, or a process forked elsewhere in the same program that has not yet exec'd,
holds a copy of the lock for a moment). At load, a file that does not parse, or whose goal id
is not its name, is set aside as ``.corrupt`` with a warning.
"""

from __future__ import annotations

import contextlib
import fcntl
import logging
import os
import time
from pathlib import Path
from typing import IO

from schemas import GoalStatus

__all__ = ["GoalStore", "StoreError"]

log = logging.getLogger("smmp.task_planner.store")


class StoreError(RuntimeError):
    """A goal could not be kept on disk; ``goal_id`` and the OS ``error`` say which and why."""

    def __init__(self, goal_id: str | None, error: OSError | str) -> None:
        reason = error.strerror or str(error) if isinstance(error, OSError) else error
        super().__init__(f"cannot store goal {goal_id}: {reason}" if goal_id else reason)
        self.goal_id, self.error = goal_id, error


class GoalStore:
    def __init__(self, directory: Path, lock_wait: float = 2.0) -> None:
        self.directory = Path(directory)
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            self._lock: IO[str] | None = (self.directory / ".lock").open("a")
        except OSError as err:
            raise StoreError(None, f"cannot use {self.directory}: {err}") from err
        deadline = time.monotonic() + lock_wait
        while True:
            try:
                fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
                return
            except BlockingIOError:
                if time.monotonic() >= deadline:
                    self._lock.close()
                    raise StoreError(None, f"another task planner holds {self.directory}") from None
                time.sleep(0.02)

    def close(self) -> None:
        """Release the directory's lock."""
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def __enter__(self) -> GoalStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def save(self, status: GoalStatus) -> None:
        path = self.directory / f"{status.id}.json"
        tmp = path.with_suffix(".json.tmp")
        try:
            with tmp.open("wb") as f:
                f.write(status.model_dump_json(indent=1).encode())
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path)
            directory = os.open(self.directory, os.O_RDONLY)
            try:
                os.fsync(directory)  # the rename itself survives a power cut
            finally:
                os.close(directory)
        except OSError as err:
            with contextlib.suppress(OSError):
                tmp.unlink()
            raise StoreError(status.id, err) from err

    def load_all(self) -> list[GoalStatus]:
        goals = []
        for path in sorted(self.directory.glob("*.json")):
            try:
                goal = GoalStatus.model_validate_json(path.read_text())
                if goal.id != path.stem:
                    raise ValueError(f"it holds goal {goal.id!r}")
            except ValueError as err:
                log.warning("goal file %s is unreadable (%s): set aside as .corrupt", path, err)
                path.rename(path.with_suffix(".corrupt"))
                continue
            goals.append(goal)
        return sorted(goals, key=lambda g: g.created)
