"""Where the parts meet: what a service may import, and that only one module imports zenoh."""

from __future__ import annotations

import ast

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
