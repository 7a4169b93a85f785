"""Where the parts meet: what a service may import, and that only one module imports zenoh."""

from __future__ import annotations

import ast

import numpy as np
import pytest

from services.topics import SERVICE_NAMES
from tests import REPO_ROOT

# what every service may lean on besides its own package
SHARED = (
    "schemas",
    "services.assets",
    "services.bus",
    "services.core",
    "services.node",
    "services.settings",
    "services.topics",
)


def _imports(path) -> list[str]:
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            if node.module == "services":  # from services import topics
                out += [f"services.{alias.name}" for alias in node.names]
            else:
                out.append(node.module)
        elif isinstance(node, ast.Import):
            out += [alias.name for alias in node.names]
    return out


@pytest.mark.parametrize("service", SERVICE_NAMES)
def test_a_service_imports_only_the_shared_modules_and_its_own_package(service):
    own = f"services.{service}"
    crossing = []
    for path in sorted((REPO_ROOT / "services" / service).rglob("*.py")):
        for module in _imports(path):
            ours = module.split(".")[0] in ("services", "schemas", "tests", "benchmarks")
            if ours and not module.startswith((own, *SHARED)):
                crossing.append(f"{path.relative_to(REPO_ROOT)} imports {module}")
    assert not crossing, "\n".join(crossing)


def test_only_the_bus_module_imports_zenoh():
    importers = {
        str(path.relative_to(REPO_ROOT))
        for folder in ("services", "schemas")
        for path in (REPO_ROOT / folder).rglob("*.py")
        if any(m.split(".")[0] == "zenoh" for m in _imports(path))
    }
    assert importers == {"services/bus.py"}


def test_every_public_definition_of_the_planners_the_controller_and_the_executive_is_documented():
    folders = [REPO_ROOT / "services" / "motion_planner", REPO_ROOT / "services" / "mpc"]
    files = [p for f in folders for p in sorted(f.glob("*.py"))]
    files.append(REPO_ROOT / "services" / "task_planner" / "executive.py")
    undocumented = []

    def visit(body, path, prefix=""):
        for node in body:
            if isinstance(node, ast.FunctionDef | ast.ClassDef) and not node.name.startswith("_"):
                if ast.get_docstring(node) is None:
                    undocumented.append(f"{path.relative_to(REPO_ROOT)}: {prefix}{node.name}")
                if isinstance(node, ast.ClassDef):
                    visit(node.body, path, f"{prefix}{node.name}.")

    for path in files:
        visit(ast.parse(path.read_text()).body, path)
    assert not undocumented, "\n".join(undocumented)


def test_table_i_is_read_by_every_service_that_limits_motion():
    from services.core.table1 import TABLE_I
    from services.motion_planner import PlannerOptions
    from services.motion_planner.timing import TimingLimits
    from services.mpc.options import MpcOptions
    from services.sim.kinematics import CommandLimits
    from services.sim.world import World

    mpc, sim, plan, timing = MpcOptions(), CommandLimits(), PlannerOptions(), TimingLimits()
    assert (mpc.linear_pick, mpc.linear_place, mpc.angular) == (
        TABLE_I.linear_pick,
        TABLE_I.linear_place,
        TABLE_I.angular,
    )
    assert (sim.linear, sim.angular, sim.arm) == (TABLE_I.linear_pick, *[TABLE_I.angular] * 2)
    assert (plan.pick_speed, plan.place_speed) == (TABLE_I.linear_pick, TABLE_I.linear_place)
    assert (timing.base_speed, timing.angular) == (TABLE_I.linear_pick, TABLE_I.angular)
    np.testing.assert_array_equal(mpc.limits(0.8), TABLE_I.velocities(0.8))
    from services.core.scene import load_scene

    world = World(load_scene("household"), check_contacts=False)
    assert world.place_limits.linear == TABLE_I.linear_place
