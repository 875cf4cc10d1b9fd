# edenet_localization: the two commands of the README are `make demo` and `make test`.
#   make deps   install system packages (apt-get; idempotent)
#   make build  configure + build into build/ (devel space build/devel)
#   make test   deps + build + every test (gtest, rostest, Python); ends "N passed, N failed"
#   make demo   deps + build + the package's main job on generated data
#   make bench  benchmarks (numbers and ratios against a baseline)
SHELL := /bin/bash
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
PY := /usr/bin/python3
# The Python tools import the package edenet_localization from the devel space.
ENV = $(BUILD_DIR)/devel/env.sh
# make bench's EDENet weights; empty: the default weights of config/localizer.yaml.
WEIGHTS ?=

.PHONY: deps build build-tests test demo bench clean

deps:
	@scripts/install_deps.sh

# The devel space sits beside the build directory, with $(BUILD_DIR)/devel a link to it:
# rosrun ignores every executable under <package>/build/, so a devel space inside
# build/ would make `rosrun edenet_localization <tool>` fail for an in-source build.
DEVEL_DIR := $(abspath $(BUILD_DIR))-devel

# catkin snapshots the test environment (catkin_generated/env_cached.sh, used by every
# ctest) at configure time and puts the devel space's Python folder on PYTHONPATH only if
# it exists then: create it first, or the rostest checkers cannot import the messages.
$(BUILD_DIR)/Makefile: CMakeLists.txt package.xml | deps
	mkdir -p $(DEVEL_DIR)/lib/python3/dist-packages
	cmake -S . -B $(BUILD_DIR) -DPYTHON_EXECUTABLE=$(PY) -DPython3_EXECUTABLE=$(PY) \
	  -DCATKIN_DEVEL_PREFIX=$(DEVEL_DIR) -DCATKIN_ENABLE_TESTING=ON $(CMAKE_FLAGS)
	ln -sfn $(DEVEL_DIR) $(BUILD_DIR)/devel

build: deps $(BUILD_DIR)/Makefile
	cmake --build $(BUILD_DIR) -j$(JOBS)

build-tests: build
	cmake --build $(BUILD_DIR) -j$(JOBS) --target tests

test: build-tests
	@scripts/run_tests.sh $(BUILD_DIR)

demo: build
	@scripts/demo.sh $(BUILD_DIR)

bench: build
	cmake --build $(BUILD_DIR) -j$(JOBS) --target benchmarks
	@set -e; for b in $(BUILD_DIR)/devel/lib/edenet_localization/bench_*; do \
	  case $$b in */bench_edenet) continue;; esac; \
	  echo "== $$b"; $(BUILD_DIR)/devel/env.sh $$b; done
	@# EDENet: the C++ engine and PyTorch single-threaded on the committed default weights
	@echo "== EDENet engine vs PyTorch ($(or $(WEIGHTS),the default weights of config/localizer.yaml))"
	$(ENV) $(PY) bench/bench_compare.py $(abspath $(BUILD_DIR))/devel/lib/edenet_localization/bench_edenet \
	  $(if $(WEIGHTS),--weights $(abspath $(WEIGHTS)))

clean:
	rm -rf $(BUILD_DIR) $(DEVEL_DIR)

# make eval: the README results table from scratch (tens of minutes; not part of make test):
# simulates the test worlds of each suite, exports the scan core's windows, runs every method
# and the online localizer (localize_bag) -> docs/results/<suite>/ (results.json, table.md, PNGs).
# grounded_v1 runs the default weights (v2), v1 beside them, and both ablations (v1 recipe,
# and the v2 recipe's runs so far, from training/);
# its online run is the default weights'. The default weights' rows search the localizer's
# depth shifts (search_depth_shifts_ns), the edenet_one_window rows the same weights without.
# The edenet_one_window*dec0.4 rows fuse that descriptor with DEC's (evaluation only; the weight
# chosen on validation worlds 301-316 and cmu 2005-2006: docs/evaluation.md, "EDENet and DEC fused").
# cmu_v1 (one channel) runs the cmu weights (v2, v1
# beside them) with their overlay (config/localizer_cmu.yaml: that model's scales and calibration).
.PHONY: eval
eval: build
	$(ENV) $(PY) scripts/generate_suite.py config/suites/grounded_v1.yaml --cache ~/.cache/edenet/suites --sets test
	$(ENV) $(PY) scripts/evaluate.py --suite ~/.cache/edenet/suites/grounded_v1 --out docs/results/grounded_v1 \
	  --cache ~/.cache/edenet/eval_windows --reuse --query-stride 2 --utm-zone 19N \
	  --methods 'ncc,dec,edenet,edenet_one_window,edenet_one_window*dec0.4,edenet_v1,edenet_conv,edenet_nodaa,edenet_conv_v2,edenet_nodaa_v2' \
	  --weights edenet_one_window=config/weights/edenet_grounded_v2.edenet \
	  --weights edenet_v1=config/weights/edenet_grounded_v1.edenet \
	  --weights edenet_conv=config/weights/edenet_grounded_conv_v1.edenet \
	  --weights edenet_nodaa=config/weights/edenet_grounded_nodaa_v1.edenet \
	  --weights edenet_conv_v2=training/edenet_grounded_conv_v2/edenet_grounded_conv_v2.edenet \
	  --weights edenet_nodaa_v2=training/edenet_grounded_nodaa_v2/edenet_grounded_nodaa_v2.edenet
	$(ENV) $(PY) scripts/generate_suite.py config/suites/cmu_v1.yaml --cache ~/.cache/edenet/suites --sets test
	$(ENV) $(PY) scripts/evaluate.py --suite ~/.cache/edenet/suites/cmu_v1 --out docs/results/cmu_v1 \
	  --cache ~/.cache/edenet/eval_windows --reuse --query-stride 2 --utm-zone 19N \
	  --methods 'ncc,dec,edenet,edenet_one_window,edenet_one_window*dec0.4,edenet_v1' --weights edenet=config/weights/edenet_cmu_v2.edenet \
	  --weights edenet_one_window=config/weights/edenet_cmu_v2.edenet \
	  --weights edenet_v1=config/weights/edenet_cmu_v1.edenet --overlay config/localizer_cmu.yaml
	@echo "== README results table (paste into README.md, Evaluation; test_readme_results.py checks it)"
	@$(ENV) $(PY) scripts/readme_table.py

# make eval-nodelet: the online numbers of grounded_v1 world 101 from the real nodelet (the
# shipped launch file on a private roscore, the bags played at their recorded rate: ~20 min)
# -> docs/results/grounded_v1_nodelet/, to set beside localize_bag's in docs/results/grounded_v1.
.PHONY: eval-nodelet
eval-nodelet: build
	$(ENV) $(PY) scripts/generate_suite.py config/suites/grounded_v1.yaml --cache ~/.cache/edenet/suites --sets test
	$(ENV) $(PY) scripts/evaluate.py --suite ~/.cache/edenet/suites/grounded_v1 --worlds 101 --out docs/results/grounded_v1_nodelet \
	  --cache ~/.cache/edenet/eval_windows --reuse --query-stride 2 --utm-zone 19N \
	  --methods edenet --online nodelet

# make sanitize: every gtest, rostest and Python test against an ASan + UBSan (+ LSan)
# build in build-asan/; any finding fails (CI runs it after make test).
SAN_BUILD_DIR ?= build-asan
.PHONY: sanitize
sanitize: deps
	$(MAKE) build-tests BUILD_DIR=$(SAN_BUILD_DIR) \
	  CMAKE_FLAGS="-DEDENET_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_FLAGS)"
	@scripts/run_sanitized_tests.sh $(SAN_BUILD_DIR)

# make fuzz: each libFuzzer target for FUZZ_SECONDS (clang, build-fuzz/), starting from and
# adding to its committed corpus test/fuzz/corpus/<target>; crashes land in
# build-fuzz/findings/ (add each to the corpus with its fix: make test replays them).
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
.PHONY: fuzz
fuzz: deps
	@mkdir -p $(FUZZ_BUILD_DIR)-devel/lib/python3/dist-packages
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD_DIR) -DPYTHON_EXECUTABLE=$(PY) -DPython3_EXECUTABLE=$(PY) \
	  -DCATKIN_DEVEL_PREFIX=$(abspath $(FUZZ_BUILD_DIR))-devel -DCATKIN_ENABLE_TESTING=OFF -DEDENET_FUZZ=ON \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
	cmake --build $(FUZZ_BUILD_DIR) -j$(JOBS) --target fuzzers
	@scripts/run_fuzzers.sh $(FUZZ_BUILD_DIR) $(FUZZ_SECONDS)

# make soak: the nodelet against a 1M-entry map (the rostests' map padded with distractor
# runs), the rainy query bag looped at its recorded rate for SOAK_MINUTES; reports memory,
# estimates per sweep, the longest gap and lost sweeps -> docs/results/soak.json.
SOAK_MINUTES ?= 10
.PHONY: soak
soak: build-tests
	cmake --build $(BUILD_DIR) -j$(JOBS) --target pad_map
	$(BUILD_DIR)/devel/env.sh $(PY) scripts/soak.py --build $(BUILD_DIR) --minutes $(SOAK_MINUTES) \
	  --json docs/results/soak.json

# make eval-real: the real-grid benchmark (config/suites/real/real_grids_v1.yaml: adjacent-line
# revisits on the survey grids in ../shared/data/real; ~15 min) -> docs/results/real_grids_v1/
# (results.json, table.md, one evaluate.py folder per site and method).
.PHONY: eval-real
eval-real: build
	$(ENV) $(PY) scripts/real_grids.py config/suites/real/real_grids_v1.yaml --out docs/results/real_grids_v1
