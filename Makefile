# `make demo` and `make test` each build .venv on first use (the project, editable, with its
# test extras), then run: the Fig. 2 teaching session filmed into out/, or the whole suite.
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

export MUJOCO_GL ?= egl

.PHONY: demo test lint bench urdf docs clean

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
	$(PY) -m leo.docs --bench out/bench.json

urdf: $(STAMP)
	$(PY) -m description.urdf

# The generated documentation: docs/cli.md and the README's transcript excerpt (tests fail when
# they are stale), then the pictures: the Fig. 2 strip and Leo's faces.
docs: $(STAMP)
	$(PY) -m leo.docs
	$(VENV)/bin/leo teach --quiet --no-goal-check --video out/fig2.mp4
	$(VENV)/bin/leo strip out/fig2.mp4 --out docs/fig2-strip.png --times 3.5,19,25.5,36,49.5,56 --width 300
	$(VENV)/bin/leo strip out/fig2.mp4 --out docs/fig2-frame.png --times 25.5 --width 640
	$(VENV)/bin/leo faces --out docs/faces.png

clean:
	rm -rf $(VENV) out
