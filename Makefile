# vlncl: one command for the main job, one for the tests. Each bootstraps what it needs:
# system GL libraries (apt-get), a virtual environment, and the package with pinned dependencies.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
WORKDIR ?= vlncl-work

.PHONY: setup sysdeps main demo test test-osmesa test-egl bench clean

setup: sysdeps $(STAMP)

sysdeps:
	@bash scripts/install-system-deps.sh

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -c constraints.txt -e '.[test]'
	@touch $(STAMP)

# The main job: Dual-SR over the val_unseen task domains of the default benchmark. It builds whatever is
# missing first (scenes, features, episodes, the base agent) and ends with each stage's wall time. On the
# default benchmark, 5 min 09 s on 2 cores with everything but the continual run cached (README).
main: setup
	$(BIN)/vlncl run-continual --domains val_unseen --workdir $(WORKDIR)

# A quick look: build the default scene set and draw one of its houses. DEMO_SCENES is where
# build-scenes --set default writes (WORKDIR/scenes/<version>-seed0); tests/test_cli.py checks they agree.
DEMO_SCENES := $(WORKDIR)/scenes/default-v5-seed0
demo: setup
	$(BIN)/vlncl build-scenes --set default --workdir $(WORKDIR) --workers 2
	$(BIN)/vlncl show-scene --scenes $(DEMO_SCENES) --scene house00 --out $(WORKDIR)/house00_map.png
	MUJOCO_GL=osmesa $(BIN)/vlncl render-panorama --scenes $(DEMO_SCENES) --scene house00 --out $(WORKDIR)/house00_pano.png

# The whole suite under OSMesa, then the rendering tests again under EGL.
test: setup test-osmesa test-egl

test-osmesa:
	MUJOCO_GL=osmesa $(BIN)/pytest -q

test-egl:
	MUJOCO_GL=egl $(BIN)/pytest -q -m render

bench: setup
	$(BIN)/python bench/bench_scenes.py --workdir $(WORKDIR)
	$(BIN)/python bench/bench_continual.py --workdir $(WORKDIR)

clean:
	rm -rf $(VENV) $(WORKDIR)
