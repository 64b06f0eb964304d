# seamless: top-level build. `make deps` installs, `make` builds, `make demo` runs the main
# job, `make test` runs every test. Sub-makefiles per part: runtime/, sim/, test/.

SHELL       := /bin/bash
.DEFAULT_GOAL := all
BUILD       := build
VENV        := .venv
PY          := $(VENV)/bin/python
# One pinned lcm-gen, called by absolute path: the venv brings a second one (pip's lcm).
LCM_GEN     := /usr/bin/lcm-gen
LCM_GEN_VERSION := 1.3.1

CC          ?= cc
CXX         ?= c++
WARN        := -Wall -Wextra -Wpedantic -Wundef -Wdouble-promotion -Wfloat-conversion -Werror
CSTD        := -std=c11 -ffp-contract=off
OPT         ?= -O2 -g
CFLAGS_BASE := $(CSTD) $(OPT) $(WARN) -fPIC
# The runtime core is stricter still (-Wconversion, -Wmissing-prototypes: docs/runtime.md),
# and built at -O3: a model prediction is on the refiner's hot path, every evaluation makes
# one (docs/models.md gives both timings, make bench-models). No -ffast-math: the
# predictions must keep the Python training's bits.
CFLAGS_CORE := $(CFLAGS_BASE) -O3 -Wconversion -Wmissing-prototypes
LCM_CFLAGS   = $(shell pkg-config --cflags lcm)
LCM_LIBS     = $(shell pkg-config --libs lcm)
ODE_CFLAGS   = $(shell pkg-config --cflags ode)
ODE_LIBS     = $(shell pkg-config --libs ode)
CMOCKA_LIBS  = $(shell pkg-config --libs cmocka)

# ---- dependencies -------------------------------------------------------------------------
DEB_PACKAGES := build-essential pkg-config libode-dev liblcm-dev liblcm-bin libglib2.0-dev \
                libnlopt-dev libcmocka-dev libeigen3-dev iproute2 util-linux python3-venv \
                clang valgrind
DEPS_STAMP  := $(VENV)/.deps-$(shell cat requirements.txt Makefile | sha256sum | cut -c1-12)

.PHONY: deps
deps: $(DEPS_STAMP)
$(DEPS_STAMP): requirements.txt
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null \
	    | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	    echo "deps: installing Debian packages:" $$missing; \
	    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing; \
	fi
	@test -x $(PY) || python3 -m venv $(VENV)
	@$(PY) -m pip install -q --disable-pip-version-check -r requirements.txt
	@$(PY) -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation \
	    -e offline -e codegen
	@rm -f $(VENV)/.deps-*; touch $@

# ---- LCM bindings -------------------------------------------------------------------------
LCM_TYPES   := $(sort $(wildcard lcm_types/*.lcm))
LCM_C_DIR   := $(BUILD)/lcm/c
LCM_PY_DIR  := $(BUILD)/lcm/python
LCM_STAMP   := $(BUILD)/lcm/.stamp
LCM_C_SRCS   = $(wildcard $(LCM_C_DIR)/*.c)

$(LCM_STAMP): $(LCM_TYPES) | $(DEPS_STAMP)
	@test "$$($(LCM_GEN) --version | awk '{print $$2}')" = "$(LCM_GEN_VERSION)" \
	    || { echo "lcm-gen $(LCM_GEN_VERSION) expected at $(LCM_GEN)"; exit 1; }
	@rm -rf $(BUILD)/lcm && mkdir -p $(LCM_C_DIR) $(LCM_PY_DIR)
	$(LCM_GEN) -c --c-cpath $(LCM_C_DIR) --c-hpath $(LCM_C_DIR) $(LCM_TYPES)
	$(LCM_GEN) -p --ppath $(LCM_PY_DIR) $(LCM_TYPES)
	@touch $@

# The generated C is compiled once into a static library shared by the runtime bridge,
# the simulator and tests (built without -Werror: it is not our code).
LCM_LIB     := $(BUILD)/lcm/libsr_lcmtypes.a
$(LCM_LIB): $(LCM_STAMP)
	@mkdir -p $(BUILD)/lcm/obj
	@for f in $(LCM_C_DIR)/*.c; do \
	    $(CC) -std=c11 -O2 -fPIC $(LCM_CFLAGS) -I$(LCM_C_DIR) -c $$f -o $(BUILD)/lcm/obj/$$(basename $${f%.c}).o || exit 1; \
	done
	@rm -f $@ && ar rcs $@ $(BUILD)/lcm/obj/*.o
.PHONY: lcm
lcm: $(LCM_LIB)

include runtime/runtime.mk
include codegen/codegen.mk
include sim/sim.mk
include test/test.mk
include test/refine/refine.mk
include runtime/cross/cross.mk
include runtime/shim/shim.mk
include test/fuzz/fuzz.mk

.PHONY: all
all: lcm runtime sim shim

# ---- the two commands of the README -------------------------------------------------------
.PHONY: demo test
demo: all
	@$(VENV)/bin/seamless demo --robot roller --robot guide

test: all test-runtime test-fuzz test-refine test-sim test-models check-models check-bindings \
      test-shim test-layers test-python

# Action models: babble the shipped actions in the simulator, train, generate the C into
# runtime/models/ (logs and babbling summaries in runtime/models/data/). Commit the result.
.PHONY: models check-models
models: all
	@$(VENV)/bin/seamless babble-all
	@$(VENV)/bin/seamless train

# Binding tables: offline/domains/*/bindings.json -> runtime/bindings/ (docs/planning.md).
# Commit the result; make test checks that the committed C is what the tables generate.
# Both need the runtime's library: it names the controllers a table may bind.
.PHONY: bindings check-bindings
bindings: $(DEPS_STAMP) $(LCM_STAMP) $(RT_SHARED)
	@$(VENV)/bin/seamless bindings

check-bindings: $(DEPS_STAMP) $(LCM_STAMP) $(RT_SHARED)
	@$(VENV)/bin/seamless bindings --check

# The committed C must be exactly what the committed logs generate.
check-models: all
	@$(VENV)/bin/seamless train --check > /dev/null && echo "check-models: ok, runtime/models/ is what its logs generate"

# Timing figures, each against a baseline measured in the same run (build/bench/*.json).
.PHONY: bench
bench: all bench-models bench-refine
	@$(PY) -m seamless.study.bench

# The soak test (docs/soak.md): 10,000 lock-step soccer episodes in the three modes through
# one simulator and one runtime, both cores loaded; failures, false failures and the RSS of
# sr_sim and sr_runtime over time (build/soak/report.json). Not part of `make test`.
.PHONY: soak
soak: all
	@$(VENV)/bin/seamless soak --out $(BUILD)/soak/report.json

# The fault table (docs/faults.md): episodes under lost and delayed messages, killed
# processes, a flood of valid states and a garbage burst (build/faults/report.json, and the
# table on stdout). Not part of `make test`.
.PHONY: faults
faults: all
	@$(VENV)/bin/seamless faults --out $(BUILD)/faults/report.json

.PHONY: clean
clean:
	rm -rf $(BUILD)
