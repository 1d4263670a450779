# freeflight — the two commands a newcomer needs (README): `make demo` and `make test`.
# Every target installs what is missing first (scripts/install-deps, Debian packages only).

JOBS ?= $(shell nproc)
RELEASE := build/release
BIN := $(RELEASE)/bin/freeflight
DEMO_DECK := examples/ramp/ramp.toml

.PHONY: all deps build demo test test-asan fuzz verify bench format clean

all: build

deps:
	@scripts/install-deps

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

# Runs the default example (the Mach 2 compression ramp) and says where its results are.
demo: build
	@$(BIN) run $(DEMO_DECK) --force
	@echo
	@echo "Open $$(ls -t $(abspath $(basename $(DEMO_DECK))-results)/flow_*.vtm | head -1) in ParaView;"
	@echo "residuals.csv (convergence), wall_*.csv (p, cp and Mach on the ramp wall) and the Plot3D files are beside it."

# Every fast test: unit, CLI, verification (the slow cases are in `make verify`).
test: build
	@cd $(RELEASE) && ctest --output-on-failure -j $(JOBS) -LE slow

# The unit tests and the short reader-fuzz replays under AddressSanitizer + UndefinedBehaviorSanitizer
# (CI runs this too).
test-asan: deps
	@cmake --preset asan-ubsan >/dev/null
	@cmake --build --preset asan-ubsan -j $(JOBS)
	@cd build/asan-ubsan && UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -L 'unit|fuzz'

# Every reader of user files fuzzed with libFuzzer under ASan + UBSan (clang), 10^6 inputs per target
# (FUZZ_RUNS=... for more or fewer); a report per target, exit 1 on any finding (fuzz/README.md).
fuzz:
	@FREEFLIGHT_WITH_FUZZ=1 scripts/install-deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	@scripts/run-fuzz build/fuzz

# The long verification cases, with a report.
# With FREEFLIGHT_WITH_PEERS=1 (install-deps then adds OpenFOAM) the report also holds the side-by-side
# run with the OpenFOAM peer on the ramp (scripts/compare-peer).
verify: build
	@cd $(RELEASE) && ctest --output-on-failure -L 'slow|verification'
	@if [ "$${FREEFLIGHT_WITH_PEERS:-0}" = 1 ]; then \
	  scripts/compare-peer $(RELEASE)/verification/ramp/report_ramp_peer.md $(RELEASE); fi
	@scripts/verify-report $(RELEASE)

bench: build
	@scripts/run-bench $(RELEASE)

# Reruns the regression tier's cases and stores their final fields as its new references, in
# tests/regression/reference/ (tests/regression/README.md): only after a change that is meant to change
# answers, with the reason in the commit message.
.PHONY: regression-refs
regression-refs: build
	@scripts/regenerate-regression-refs $(RELEASE)

format:
	@find src tests bench verification fuzz -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf build
