# Two commands set up everything on a fresh machine: `make book` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp
HTML := _build/html

.PHONY: book test lint unit nbval check-book lab serve bench lock clean

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e ".[dev]"
	touch $@

book: $(STAMP)
	$(BIN)/jupyter-book build . --warningiserror --keep-going

test: $(STAMP) lint unit nbval check-book

lint: $(STAMP)
	$(BIN)/ruff check rocketlib tests benchmarks

unit: $(STAMP)
	$(BIN)/python -m pytest tests

nbval: $(STAMP)
	$(BIN)/python -m pytest --nbval --nbval-sanitize-with tests/nbval_sanitize.cfg -p no:randomly book

check-book: book

lab: $(STAMP)
	$(BIN)/jupyter lab book

serve:
	$(BIN)/python -m http.server --directory $(HTML) 8000

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_gravity_turn.py

lock: $(STAMP)
	$(BIN)/python -m pip freeze --exclude-editable > constraints.txt

clean:
	rm -rf _build
