# One venv per interpreter (.venv for the default python3.11, .venv-python3.12 for
# `make test PYTHON=python3.12`); `make install` is idempotent and quick when nothing changed.
# Installs pin every dependency to constraints.txt, the lock (`make lock` rewrites it).
PYTHON ?= python3.11
# a pyenv shim that is not activated answers "command not found": use the version's own binary
PYTHON_BIN := $(shell $(PYTHON) --version >/dev/null 2>&1 && command -v $(PYTHON) || \
	ls -1 $${PYENV_ROOT:-$$HOME/.pyenv}/versions/*/bin/$(PYTHON) 2>/dev/null | tail -n 1)
VENV   := $(if $(filter python3.11,$(PYTHON)),.venv,.venv-$(notdir $(PYTHON)))
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
SCENE  ?= household
CLOCK  ?= lockstep
PYTEST_ARGS ?=

.PHONY: install demo test test-full test-netns bench bench-full up down lint format schemas lock clean

# BLASFEO for this CPU's AVX2 under the MPC's HPIPM (services/mpc/blasfeo.py; about 45 s once)
$(STAMP): pyproject.toml setup.py constraints.txt third_party/blasfeo/sources.txt
	@test -n "$(PYTHON_BIN)" || { echo "needs $(PYTHON) (on PATH or under pyenv)"; exit 1; }
	@test -x $(PY) || $(PYTHON_BIN) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt -e ".[dev]"
	$(PY) -m services.mpc.blasfeo build third_party/blasfeo
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(PY) -m services demo --scene $(SCENE) --clock $(CLOCK)

test: $(STAMP)
	$(PY) -m pytest -q $(PYTEST_ARGS)

# the stack across network namespaces, as separate hosts (needs root; skipped, saying why, if not)
test-full: $(STAMP)
	$(PY) -m pytest -q -m full $(PYTEST_ARGS)

test-netns: $(STAMP)
	$(PY) -m pytest -q -m netns $(PYTEST_ARGS)

bench: $(STAMP)
	$(PY) -m benchmarks

# the kitchen's spot classes and the pedestrian encounters at 50 starts each, 100 generated
# households (about 35 min more)
bench-full: $(STAMP)
	SMMP_BENCH_KITCHEN_SEEDS=50 SMMP_BENCH_ENCOUNTERS=50 SMMP_BENCH_HOUSEHOLDS=100 $(PY) -m benchmarks

# secrets from the environment or deploy/.env (deploy/.env.example lists them)
up:
	docker compose -f deploy/docker-compose.yml up --build

# compose interpolates the whole file even to stop it: stopping needs none of the secrets
down:
	SMMP_ZENOH_PASSWORD=unused SMMP_GATEWAY_TOKEN=unused \
		docker compose -f deploy/docker-compose.yml down

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

format: $(STAMP)
	$(VENV)/bin/ruff check --fix .
	$(VENV)/bin/ruff format .

schemas: $(STAMP)
	$(PY) -m schemas export build/schemas

# the lock: what the default venv resolved from pyproject.toml, without the project itself
lock: $(STAMP)
	{ sed -n '1,3p' constraints.txt; $(PY) -m pip freeze --exclude-editable | grep -v '^smmp'; } \
		> constraints.txt.new && mv constraints.txt.new constraints.txt

clean:
	rm -rf .venv .venv-* build .bench .pytest_cache .ruff_cache
