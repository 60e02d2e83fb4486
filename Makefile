# Two entry points on a fresh machine: `make demo` (the main job) and `make test`.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
# the package's optional extras to install: the test tools, the ROS 2 node's (rclpy and its
# messages are wheels from the package index), the ROS 2 package's build tools (dev: colcon,
# catkin_pkg) and the MCP server's (the mcp SDK), so tests/test_ros.py,
# tests/test_ros_package.py and tests/test_mcp.py run instead of skipping;
# `make test EXTRAS=test` leaves them out
EXTRAS ?= test,ros,dev,mcp
STAMP  := $(VENV)/.installed-$(EXTRAS)

.PHONY: demo test install reproduce bench clean clean-cache

# pyproject.toml gives compatible ranges, constraints.txt the exact versions installed here
# (torch==2.13.0: pip takes the CPU wheel from the machine's local file).
$(STAMP): pyproject.toml constraints.txt
	@echo "installing navplan and its dependencies into $(VENV) (once; a few minutes)"
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt -e '.[$(EXTRAS)]'
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/navplan demo

test: $(STAMP)
	$(PY) -m pytest

reproduce: $(STAMP)
	$(VENV)/bin/navplan reproduce

bench: $(STAMP)
	$(VENV)/bin/navplan bench train --json results/bench-train.json
	$(VENV)/bin/navplan bench translate --json results/bench-translate.json

clean:
	rm -rf $(VENV) demo-output

# the rebuilt graphs are cached outside the checkout, where navplan.data.dataset.cache_dir()
# puts them: $NAVPLAN_CACHE, default ~/.cache/navplan
clean-cache:
	rm -rf "$${NAVPLAN_CACHE:-$${XDG_CACHE_HOME:-$$HOME/.cache}/navplan}"
