# SPDX-License-Identifier: LGPL-2.1-or-later
# freecad-aesthetic: set-up, demo and tests on Debian (FreeCAD from Debian's packages).
PYTHON   ?= /usr/bin/python3
PACKAGES := freecad-python3 python3-numpy python3-scipy python3-matplotlib python3-pytest \
            python3-hypothesis python3-mpmath xvfb xauth
SUDO     := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
OUT      ?= $(CURDIR)/demo-output
# FreeCAD's user Mod folder, as FreeCAD itself reports it (FreeCAD.getUserAppDataDir() + "Mod").
MOD_DIR   = $(shell $(PYTHON) tests/freecad_paths.py mod-dir)
LINK      = $(MOD_DIR)/freecad-aesthetic
BENCH_ROWS = $(CURDIR)/test-output/bench-rows.jsonl
BENCH_VENV ?= /tmp/freecad-aesthetic-bench-venv

.PHONY: deps install uninstall demo test test-core test-freecad test-gui screenshots bench \
        translations

deps:
	@if command -v freecadcmd >/dev/null && command -v xvfb-run >/dev/null && command -v xauth >/dev/null \
	    && $(PYTHON) -c "import numpy, scipy, matplotlib, pytest, hypothesis, mpmath" 2>/dev/null; then \
	  echo "dependencies: present"; \
	else \
	  echo "dependencies: installing $(PACKAGES)"; \
	  $(SUDO) apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -q $(PACKAGES); \
	fi

install: deps
	@mkdir -p "$(MOD_DIR)"
	@ln -sfn "$(CURDIR)" "$(LINK)"
	@echo "installed: $(LINK) -> $(CURDIR)"

uninstall:
	@if [ -L "$(LINK)" ]; then rm "$(LINK)" && echo "removed $(LINK)"; else echo "not installed"; fi

demo: install
	@mkdir -p "$(OUT)"
	AESTHETIC_DEMO_OUT="$(OUT)" freecadcmd "$(CURDIR)/demo/run_demo.py"

test: install
	$(PYTHON) -m pytest -q -p no:cacheprovider tests

test-core:
	$(PYTHON) -m pytest -q -p no:cacheprovider tests/core

test-freecad: install
	$(PYTHON) -m pytest -q -p no:cacheprovider tests/freecad

test-gui: install
	$(PYTHON) -m pytest -q -p no:cacheprovider tests/gui

# The GUI tests write their screenshots to test-output/; this refreshes the README's.
screenshots: test-gui
	cp test-output/screenshot-*.png docs/

bench: install
	@mkdir -p test-output && rm -f $(BENCH_ROWS)
	FA_BENCH_ROWS=$(BENCH_ROWS) $(PYTHON) bench/bench_analyze.py
	FA_BENCH_ROWS=$(BENCH_ROWS) $(PYTHON) bench/bench_scaling.py
	FA_BENCH_ROWS=$(BENCH_ROWS) $(PYTHON) bench/bench_joins.py
	FA_BENCH_ROWS=$(BENCH_ROWS) $(PYTHON) bench/bench_comb.py
	FA_BENCH_ROWS=$(BENCH_ROWS) $(PYTHON) bench/bench_tcubic_auto.py --sets 40 --grid 13 9
	FA_BENCH_ROWS=$(BENCH_ROWS) $(PYTHON) bench/bench_fairing.py --edges 100
	@# pyclothoids (the LAC baseline) is a bench-only dependency, in a venv of its own.
	@if $(PYTHON) -m venv --system-site-packages $(BENCH_VENV) >/dev/null 2>&1 \
	    && $(BENCH_VENV)/bin/pip install -q pyclothoids >/dev/null 2>&1; then \
	  FA_BENCH_ROWS=$(BENCH_ROWS) $(BENCH_VENV)/bin/python bench/bench_lac.py; \
	else \
	  echo '{"skipped": "bench_lac.py: no venv with pyclothoids (python3-venv, network)"}' \
	    >> $(BENCH_ROWS); \
	fi
	FA_BENCH_ROWS=$(BENCH_ROWS) QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox \
	    xvfb-run -a -s "-screen 0 1600x1000x24" freecad bench/bench_gui.py 200
	@$(PYTHON) bench/table.py $(BENCH_ROWS)

# translations/AestheticCurves.ts from the GUI's texts (lupdate of Qt 6 reads Python; PySide6's
# pyside6-lupdate is one).  A translator's AestheticCurves_<lang>.qm goes beside it.
LUPDATE ?= pyside6-lupdate
translations:
	$(LUPDATE) -no-obsolete $(wildcard freecad_aesthetic/gui/*.py) InitGui.py -ts translations/AestheticCurves.ts
