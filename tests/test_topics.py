"""The topic table: one place pairs every key with its model and its delivery."""

from __future__ import annotations

import re

from schemas import ALL_MODELS
from services import topics
from tests import REPO_ROOT


def test_every_topic_and_service_carries_a_registered_message_model():
    for topic in topics.ALL_TOPICS:
        assert topic.model in ALL_MODELS, topic
    for service in topics.ALL_SERVICES:
        assert service.request in ALL_MODELS and service.reply in ALL_MODELS, service
    keys = [t.key for t in topics.ALL_TOPICS] + [s.key for s in topics.ALL_SERVICES]
    assert len(set(keys)) == len(keys), "a key is declared twice"


def test_no_module_but_the_table_spells_a_key():
    """A key string anywhere else would be a second, unchecked pairing of key and model."""
    keys = [t.key for t in topics.ALL_TOPICS] + [s.key for s in topics.ALL_SERVICES]
    # a bare key with a slash, or any key under the default root ("events" is also a word)
    spelled = [f'"{k}"' for k in keys if "/" in k] + [f'"smmp/{k}' for k in keys]
    pattern = re.compile("|".join(re.escape(s) for s in spelled))
    table = REPO_ROOT / "services" / "topics.py"
    found = []
    for folder in ("services", "benchmarks", "tests"):
        for path in sorted((REPO_ROOT / folder).rglob("*.py")):
            if path != table and pattern.search(path.read_text()):
                found.append(str(path.relative_to(REPO_ROOT)))
    assert not found, found


def test_the_readme_shows_the_table_as_it_is():
    assert topics.delivery_table() in (REPO_ROOT / "README.md").read_text()


def test_lockstep_streams_are_lossless_only_in_lockstep():
    assert topics.MPC_COMMAND.lossless(lockstep=True)
    assert not topics.MPC_COMMAND.lossless(lockstep=False)
    assert topics.MPC_RESULT.lossless(lockstep=False)
    assert not topics.MPC_STATS.lossless(lockstep=True)
