"""Package discovery, the one thing pyproject.toml cannot say: robots/ and pddl/ stay at the
top of the repository and travel in the wheel as ``services.assets.robots`` and
``services.assets.pddl`` (see services/assets/__init__.py); everything else is in
pyproject.toml."""

from setuptools import find_namespace_packages, setup

ASSETS = {"services.assets.robots": "robots", "services.assets.pddl": "pddl"}

setup(
    packages=[
        *find_namespace_packages(include=["schemas*", "services*"], exclude=["*.__pycache__"]),
        *ASSETS,
    ],
    package_dir=ASSETS,
)
