# Two commands do all set-up on a fresh machine: `make demo` and `make test`.
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.mpv-installed

.PHONY: demo test test-slow lint bench clean

$(STAMP): setup.py setup.cfg package.xml pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e ".[ros,test,bench,robots]"
	@touch $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/mpv warm-up
	$(VENV)/bin/mpv demo all

test: $(STAMP)
	$(PY) -m pytest -q -m "not slow or ci"

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/mypy
	$(VENV)/bin/lint-imports

test-slow: $(STAMP)
	$(PY) -m pytest -q -m slow

bench: $(STAMP)
	$(VENV)/bin/mpv bench --collision

clean:
	rm -rf $(VENV) mpv_out build *.egg-info
