# Two commands on a fresh machine: `make run` (the main job) and `make test` (the whole suite).
# Each creates .venv from the project's own files when it is missing.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run episode test bench clean-venv

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade --quiet pip
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/python -m explore_rl.cli.demo

episode: $(STAMP)
	$(BIN)/python -m explore_rl.cli.episode

test: $(STAMP)
	$(BIN)/python -m ruff check explore_rl tests
	$(BIN)/python -m pytest -q

bench: $(STAMP)
	$(BIN)/python -m explore_rl.bench env

clean-venv:
	rm -rf $(VENV)
