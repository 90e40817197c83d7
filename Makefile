# `make demo` and `make test` each build .venv on first use (the project, editable, with its
# test extras), then run: the Fig. 2 teaching session filmed into out/, or the whole suite.
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

export MUJOCO_GL ?= egl

.PHONY: demo test lint bench urdf clean

$(STAMP): pyproject.toml
	test -d $(VENV) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/leo teach --video out/fig2.mp4 --report out/fig2.json

test: $(STAMP)
	$(VENV)/bin/ruff check .
	$(PY) -m pytest

bench: $(STAMP)
	$(VENV)/bin/leo bench --json out/bench.json

urdf: $(STAMP)
	$(PY) -m description.urdf

clean:
	rm -rf $(VENV) out
