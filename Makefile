# The two commands:   make run   (the main job)      make test   (everything CI checks)
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
SCENE  ?=

.PHONY: setup run test lint bench clean services bytecode

$(BIN)/itr: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	$(BIN)/python -m pip install --quiet -e plugins/itr-plugin-example
	$(COMPILE)
	touch $(BIN)/itr

# An editable install compiles nothing, and where PYTHONDONTWRITEBYTECODE is set nothing is ever
# written: every command would compile the modules it imports again (50-80 ms a start). A wheel
# install compiles them; so does this (Python recompiles in memory any module edited since).
COMPILE = $(BIN)/python -m compileall -q itr_engine itr_tui plugins >/dev/null
bytecode: setup
	@$(COMPILE)

setup: $(BIN)/itr

run: setup bytecode
	$(BIN)/itr tui $(SCENE)

lint: setup
	$(BIN)/ruff check itr_engine itr_tui tests examples plugins
	$(BIN)/mypy

# redis-server for the Redis store's tests; Debian's chromium and its driver for the browser test of itr web
services:
	@(command -v redis-server && command -v chromium && command -v chromedriver) >/dev/null \
	  || (apt-get update -qq && apt-get install -y -qq redis-server chromium chromium-driver >/dev/null) \
	  || echo "note: redis-server or chromium could not be installed; the tests that need them will say so"

test: lint services bytecode
	$(BIN)/pytest

bench: setup
	$(BIN)/itr bench engine --sessions 10000

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .mypy_cache .ruff_cache
