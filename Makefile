# The two commands: `make run` (the main job) and `make test` (the whole suite).
# Each creates .venv when it is missing and installs the project into it.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
RUN ?= runs/default

.PHONY: install constraints run test test-fast lint format bench domains reference results docs clean

install: $(STAMP)

# constraints.txt pins every dependency to the versions the suite passed with
$(STAMP): pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[dev]'
	touch $(STAMP)

# after a dependency changed in pyproject.toml: install it unpinned, then record the versions
constraints:
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	{ sed -n '1,3p' constraints.txt; $(BIN)/python -m pip freeze --exclude-editable | grep -v '^playpen'; } > constraints.new
	mv constraints.new constraints.txt

run: install
	$(BIN)/playpen run --out $(RUN)

test: install lint
	$(BIN)/python -m pytest

# everything but the tests that explore the full default run (marked slow)
test-fast: install lint
	$(BIN)/python -m pytest -m "not slow"

lint: install
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: install
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

# domains/: the default run's PDDL (a test checks it is regenerated unchanged)
domains: run
	$(BIN)/playpen export $(RUN) --out domains --examples

# docs/reference/cli.md and config.md, generated from the code (a test checks they are current)
reference: install
	$(BIN)/python -m playpen.reference docs/reference

# the README's "Latest figures" and docs/results.md's table, written from the raw results
# benchmarks/results/cited.toml names (a test checks they are current)
results: install
	$(BIN)/python benchmarks/headlines.py

# the documentation site into site/; --strict: a broken link or anchor fails the build
docs: install
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --site-dir site

bench: install
	$(BIN)/python benchmarks/bench_explore.py
	$(BIN)/python benchmarks/bench_learn.py

clean:
	rm -rf $(VENV) build site *.egg-info .pytest_cache .ruff_cache
