"""Every message model round-trips through JSON, names the field a bad payload gets wrong,
and exports its JSON Schema."""

from __future__ import annotations

import json

import pytest
from pydantic import ValidationError

from schemas import ALL_MODELS, MODELS_BY_ID, GoalRequest, MotionPlanReply, Pose, Trajectory
from schemas.__main__ import export
from tests.samples import SAMPLES, TRAJECTORY


def test_every_model_has_a_sample():
    assert {type(s) for s in SAMPLES} == set(ALL_MODELS)


def test_schema_ids_are_unique_and_versioned():
    assert len(MODELS_BY_ID) == len(ALL_MODELS)
    for model in ALL_MODELS:
        name, version = model.schema_id().rsplit("/", 1)
        assert name.startswith("smmp.") and int(version) >= 1


@pytest.mark.parametrize("sample", SAMPLES, ids=lambda s: type(s).__name__)
def test_round_trip_through_json(sample):
    model = type(sample)
    again = model.model_validate_json(sample.model_dump_json())
    assert again == sample
    assert again.model_dump() == sample.model_dump()


@pytest.mark.parametrize("sample", SAMPLES, ids=lambda s: type(s).__name__)
def test_unknown_field_is_refused_by_name(sample):
    data = json.loads(sample.model_dump_json())
    data["bogus_field"] = 1
    with pytest.raises(ValidationError) as err:
        type(sample).model_validate(data)
    assert "bogus_field" in str(err.value)


def test_wrong_type_names_the_field():
    with pytest.raises(ValidationError) as err:
        Pose.model_validate({"position": [1, 2, "three"], "orientation": [0, 0, 0, 1]})
    assert "position" in str(err.value)
    with pytest.raises(ValidationError) as err:
        Pose.model_validate({"position": [1, 2, 3], "orientation": [0, 0, 0, 5]})
    assert "orientation" in str(err.value) and "unit norm" in str(err.value)


def test_malformed_fact_is_refused():
    with pytest.raises(ValidationError) as err:
        GoalRequest(facts=["on tea_can desk"])
    assert "facts" in str(err.value)


def test_trajectory_rows_must_match_names():
    data = TRAJECTORY.model_dump()
    data["positions"] = [[0.0] * 8, [0.0] * 9]
    with pytest.raises(ValidationError) as err:
        Trajectory.model_validate(data)
    assert "positions" in str(err.value)


def test_reply_carries_exactly_one_of_trajectory_and_error():
    with pytest.raises(ValidationError):
        MotionPlanReply(request_id="r", ok=True)


def test_export_writes_every_schema(tmp_path):
    written = export(tmp_path)
    assert len(written) == len(ALL_MODELS)
    schema = json.loads((tmp_path / "smmp.geometry.Pose.v1.json").read_text())
    assert schema["x-schema-name"] == "smmp.geometry.Pose"
    assert "position" in schema["properties"]


def _float_paths(value, path=()):
    """Every float in a dumped message, with its path."""
    if isinstance(value, float):
        yield path
    elif isinstance(value, dict):
        for k, v in value.items():
            yield from _float_paths(v, (*path, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _float_paths(v, (*path, i))


def _with(data, path, value):
    data = json.loads(json.dumps(data))
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return data


@pytest.mark.parametrize("sample", SAMPLES, ids=lambda s: type(s).__name__)
def test_no_message_carries_a_non_finite_number(sample):
    """Every float of every message: NaN and infinities are refused wherever they appear
    (typed fields; free-form ``data``/``detail`` dicts are the sender's own)."""
    data = json.loads(sample.model_dump_json())
    paths = [p for p in _float_paths(data) if "data" not in p and "detail" not in p]
    for path in paths:
        for bad in (float("nan"), float("inf"), float("-inf")):
            with pytest.raises(ValidationError):
                type(sample).model_validate(_with(data, path, bad))


def _unbounded(node, path: str, out: list[str]) -> None:
    if isinstance(node, dict):
        kind = node.get("type")
        if kind == "array" and "maxItems" not in node:
            out.append(f"{path}: a list without maxItems")
        if kind == "string" and not {"maxLength", "enum", "const"} & node.keys():
            out.append(f"{path}: a string without maxLength")
        extra = node.get("additionalProperties")
        if kind == "object" and extra not in (None, False) and "maxProperties" not in node:
            out.append(f"{path}: a dict without maxProperties")
        for key, value in node.items():
            _unbounded(value, f"{path}.{key}", out)
    elif isinstance(node, list):
        for i, value in enumerate(node):
            _unbounded(value, f"{path}[{i}]", out)


def test_every_list_string_and_dict_of_every_message_is_bounded():
    found: list[str] = []
    for model in ALL_MODELS:
        _unbounded(model.model_json_schema(), model.__name__, found)
    assert not found, "\n".join(found)


def test_bounds_refuse_what_is_too_large_and_cut_free_text():
    from schemas import Event, FactSet, GoalStatus
    from schemas.limits import MAX_FACTS, MAX_TEXT

    with pytest.raises(ValidationError, match="facts"):
        FactSet(stamp=0, version=1, facts=["(closed cabinet)"] * (MAX_FACTS + 1))
    with pytest.raises(ValidationError, match="data"):
        Event(kind="service", source="x", message="m", wall_time=0, data={"blob": "x" * 70_000})
    long = GoalStatus(
        id="g",
        facts=["(closed cabinet)"],
        status="failed",
        reason="why " * 5000,
        created=0,
        updated=0,
    )
    assert len(long.reason) == MAX_TEXT and long.reason.startswith("why why")
