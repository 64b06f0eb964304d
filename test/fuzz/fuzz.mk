# test/fuzz/: libFuzzer on the runtime's decoders of outside input. Included by the
# top-level Makefile; paths relative to the repository.
#   make test-fuzz   every fuzzer, bounded: the plan fuzzer FUZZ_RUNS inputs or 20 s, the
#                    others FUZZ_TEST_RUNS inputs or FUZZ_TEST_TIME s each, whichever first,
#                    from their seed corpora alone (part of make test)
#   make fuzz        each for FUZZ_TIME s (600), on corpora kept in build/fuzz/corpus-long-*
# The fuzzers: fuzz_plan (plan_t: decode, instantiate, fill), fuzz_state (state_t),
# fuzz_arm_state (arm_state_t), fuzz_chain (chain_t on the soccer executor), fuzz_arm_chain
# (chain_t on the arm executor), fuzz_bridge_seq (sequences of states, chains, plans and
# polls to the soccer bridge), fuzz_sim_ctrl and fuzz_arm_ctrl (the simulators' sim_ctrl_t,
# arm_ctrl_t and command decoders, with the reset's validation on an ODE world). Built with clang, -fsanitize=fuzzer,address,undefined, from
# the sources (the runtime core, the binding tables, the models, the bridge, and the
# generated LCM C), not from the gcc objects. The seeds are written by small C programs at
# build time: nothing binary is committed. Crash inputs, if any, land in build/fuzz/
# (-artifact_prefix).

FUZZ_BUILD    := $(BUILD)/fuzz
FUZZ_CC       := clang
FUZZ_SAN      := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# The gcc builds are the lint (-Werror); clang's own extra warnings (it calls INFINITY in a
# double a float promotion) are shown here but do not stop the fuzzer.
FUZZ_CFLAGS   := $(CSTD) -O1 -g $(filter-out -Werror,$(WARN)) -Wno-double-promotion $(FUZZ_SAN) \
                 -fsanitize=fuzzer-no-link
FUZZ_SRCS     := $(RT_CORE_SRCS) $(RT_MODEL_SRCS) $(RT_BINDING_SRCS) runtime/src/bridge/bridge.c
FUZZ_OBJS     := $(patsubst %.c,$(FUZZ_BUILD)/obj/%.o,$(FUZZ_SRCS))
FUZZ_TARGETS  := state arm_state chain arm_chain bridge_seq sim_ctrl arm_ctrl
FUZZ_BINS     := $(foreach t,$(FUZZ_TARGETS),$(FUZZ_BUILD)/fuzz_$(t))
FUZZ_SEEDS2   := $(FUZZ_BUILD)/fuzz_seeds
FUZZ_TEST_RUNS ?= 20000
FUZZ_TEST_TIME ?= 6
.SECONDARY: $(foreach t,plan state arm_state chain arm_chain bridge_seq,$(FUZZ_BUILD)/obj/test/fuzz/fuzz_$(t).o)
FUZZ_LCM_LIB  := $(FUZZ_BUILD)/libsr_lcmtypes.a
FUZZ_PLAN     := $(FUZZ_BUILD)/fuzz_plan
FUZZ_SEEDS    := $(FUZZ_BUILD)/fuzz_plan_seeds
FUZZ_CORPUS   := $(FUZZ_BUILD)/corpus
FUZZ_RUNS     ?= 300000
FUZZ_TIME     ?= 600
# Room for an encoded plan_t (fixed size, docs/protocol.md gives it), and for a little more.
FUZZ_OPTS     := -seed=1 -max_len=4096 -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/

.PHONY: test-fuzz fuzz

$(FUZZ_BUILD)/obj/%.o: %.c | $(LCM_LIB)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_CFLAGS) $(RT_INC) $(RT_LCM_INC) -MMD -MP -c $< -o $@

-include $(FUZZ_OBJS:.o=.d)

# The generated LCM C, instrumented too (the decoder is what is fuzzed); not our code, so
# without our warnings.
$(FUZZ_LCM_LIB): $(LCM_STAMP)
	@rm -rf $(FUZZ_BUILD)/lcm && mkdir -p $(FUZZ_BUILD)/lcm
	@for f in $(LCM_C_DIR)/*.c; do \
	    $(FUZZ_CC) -std=c11 -O1 -g $(FUZZ_SAN) -fsanitize=fuzzer-no-link $(LCM_CFLAGS) \
	        -I$(LCM_C_DIR) -c $$f -o $(FUZZ_BUILD)/lcm/$$(basename $${f%.c}).o || exit 1; \
	done
	@rm -f $@ && ar rcs $@ $(FUZZ_BUILD)/lcm/*.o

$(FUZZ_PLAN): $(FUZZ_BUILD)/obj/test/fuzz/fuzz_plan.o $(FUZZ_OBJS) $(FUZZ_LCM_LIB)
	$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $< $(FUZZ_OBJS) $(FUZZ_LCM_LIB) $(LCM_LIBS) -lm

# The arm chain fuzzer is the chain fuzzer on the arm's bridge.
$(FUZZ_BUILD)/obj/test/fuzz/fuzz_arm_chain.o: test/fuzz/fuzz_chain.c | $(LCM_LIB)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -DFUZZ_ARM $(RT_INC) $(RT_LCM_INC) -MMD -MP -c $< -o $@

-include $(FUZZ_BUILD)/obj/test/fuzz/*.d

$(FUZZ_BUILD)/fuzz_%: $(FUZZ_BUILD)/obj/test/fuzz/fuzz_%.o $(FUZZ_OBJS) $(FUZZ_LCM_LIB)
	$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $< $(FUZZ_OBJS) $(FUZZ_LCM_LIB) $(LCM_LIBS) -lm

# The simulators' control decoders: their plant files (included by the target), the plant
# loop and the world, with ODE (not instrumented) linked.
FUZZ_SIM_CFLAGS = $(FUZZ_CFLAGS) -D_DEFAULT_SOURCE $(ODE_CFLAGS) $(LCM_CFLAGS) -I$(LCM_C_DIR) \
                  -Isim -Iruntime/include
FUZZ_SIM_COMMON := sim/plant_loop.c sim/lcm_bus.c
FUZZ_SIM_SOCCER := sim/sim_rng.c sim/diff_drive.c sim/soccer_world.c sim/soccer_trials.c
FUZZ_SIM_ARM    := sim/arm_world.c
$(FUZZ_BUILD)/fuzz_sim_ctrl: test/fuzz/fuzz_sim_ctrl.c sim/plant.c $(FUZZ_SIM_COMMON) \
                             $(FUZZ_SIM_SOCCER) $(SIM_HEADERS) $(FUZZ_LCM_LIB)
	$(FUZZ_CC) $(FUZZ_SIM_CFLAGS) -fsanitize=fuzzer -o $@ $< $(FUZZ_SIM_COMMON) \
	    $(FUZZ_SIM_SOCCER) $(FUZZ_LCM_LIB) $(LCM_LIBS) $(ODE_LIBS) -lm
$(FUZZ_BUILD)/fuzz_arm_ctrl: test/fuzz/fuzz_sim_ctrl.c sim/arm_plant.c $(FUZZ_SIM_COMMON) \
                             $(FUZZ_SIM_ARM) $(SIM_HEADERS) $(FUZZ_LCM_LIB)
	$(FUZZ_CC) $(FUZZ_SIM_CFLAGS) -DFUZZ_ARM -fsanitize=fuzzer -o $@ $< $(FUZZ_SIM_COMMON) \
	    $(FUZZ_SIM_ARM) $(FUZZ_LCM_LIB) $(LCM_LIBS) $(ODE_LIBS) -lm

$(FUZZ_SEEDS2): test/fuzz/fuzz_seeds.c $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_BASE) $(RT_INC) $(RT_LCM_INC) -o $@ $< $(LCM_LIB) $(LCM_LIBS) -lm

# One run of fuzz_$(1), seeded by fuzz_seeds $(1): $(2) the corpus it writes to, $(3) its
# limits.
define fuzz_run_target
	@rm -rf $(FUZZ_BUILD)/seeds-$(1) && mkdir -p $(FUZZ_BUILD)/seeds-$(1) $(2)
	@$(FUZZ_SEEDS2) $(1) $(FUZZ_BUILD)/seeds-$(1)
	@log=$(FUZZ_BUILD)/$(notdir $(2)).log; \
	if ! $(FUZZ_BUILD)/fuzz_$(1) $(FUZZ_OPTS) $(3) $(2) $(FUZZ_BUILD)/seeds-$(1) > $$log 2>&1; then \
	    tail -60 $$log; echo "fuzz_$(1): FAILED, see $$log and $(FUZZ_BUILD)/crash-*"; exit 1; \
	fi; \
	grep -E '^(stat::number_of_executed_units|stat::new_units_added)' $$log | tr '\n' ' '; \
	echo "fuzz_$(1): ok, no crash, leak or undefined behaviour ($$log)"
endef

$(FUZZ_SEEDS): test/fuzz/fuzz_plan_seeds.c $(RT_CORE_LIB) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_BASE) $(RT_INC) $(RT_LCM_INC) -o $@ $< $(RT_CORE_LIB) $(LCM_LIB) $(LCM_LIBS) -lm

# One run of fuzz_plan: $(1) the corpus it writes to, $(2) its limits; prints libFuzzer's
# final statistics (runs, executions per second, coverage, corpus).
define fuzz_run
	@rm -rf $(FUZZ_CORPUS) && mkdir -p $(FUZZ_CORPUS) $(1)
	@$(FUZZ_SEEDS) $(FUZZ_CORPUS)
	@log=$(FUZZ_BUILD)/$(notdir $(1)).log; \
	if ! $(FUZZ_PLAN) $(FUZZ_OPTS) $(2) $(1) $(FUZZ_CORPUS) > $$log 2>&1; then \
	    tail -60 $$log; echo "fuzz_plan: FAILED, see $$log and $(FUZZ_BUILD)/crash-*"; exit 1; \
	fi; \
	grep -E '^#[0-9]+[[:space:]]+DONE' $$log | tail -1; \
	grep -E '^(Done|stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added)' $$log; \
	echo "fuzz_plan: ok, no crash, leak or undefined behaviour ($$log)"
endef

test-fuzz: $(FUZZ_PLAN) $(FUZZ_SEEDS) $(FUZZ_BINS) $(FUZZ_SEEDS2)
	@rm -rf $(FUZZ_BUILD)/corpus-test $(FUZZ_BUILD)/corpus-test-*
	$(call fuzz_run,$(FUZZ_BUILD)/corpus-test,-runs=$(FUZZ_RUNS) -max_total_time=20)
	$(call fuzz_run_target,state,$(FUZZ_BUILD)/corpus-test-state,-runs=$(FUZZ_TEST_RUNS) -max_total_time=$(FUZZ_TEST_TIME))
	$(call fuzz_run_target,arm_state,$(FUZZ_BUILD)/corpus-test-arm_state,-runs=$(FUZZ_TEST_RUNS) -max_total_time=$(FUZZ_TEST_TIME))
	$(call fuzz_run_target,chain,$(FUZZ_BUILD)/corpus-test-chain,-runs=$(FUZZ_TEST_RUNS) -max_total_time=$(FUZZ_TEST_TIME))
	$(call fuzz_run_target,arm_chain,$(FUZZ_BUILD)/corpus-test-arm_chain,-runs=$(FUZZ_TEST_RUNS) -max_total_time=$(FUZZ_TEST_TIME))
	$(call fuzz_run_target,bridge_seq,$(FUZZ_BUILD)/corpus-test-bridge_seq,-runs=$(FUZZ_TEST_RUNS) -max_total_time=$(FUZZ_TEST_TIME))
	$(call fuzz_run_target,sim_ctrl,$(FUZZ_BUILD)/corpus-test-sim_ctrl,-runs=$(FUZZ_TEST_RUNS) -max_total_time=$(FUZZ_TEST_TIME))
	$(call fuzz_run_target,arm_ctrl,$(FUZZ_BUILD)/corpus-test-arm_ctrl,-runs=$(FUZZ_TEST_RUNS) -max_total_time=$(FUZZ_TEST_TIME))

fuzz: $(FUZZ_PLAN) $(FUZZ_SEEDS) $(FUZZ_BINS) $(FUZZ_SEEDS2)
	$(call fuzz_run,$(FUZZ_BUILD)/corpus-long,-max_total_time=$(FUZZ_TIME))
	$(call fuzz_run_target,state,$(FUZZ_BUILD)/corpus-long-state,-max_total_time=$(FUZZ_TIME))
	$(call fuzz_run_target,arm_state,$(FUZZ_BUILD)/corpus-long-arm_state,-max_total_time=$(FUZZ_TIME))
	$(call fuzz_run_target,chain,$(FUZZ_BUILD)/corpus-long-chain,-max_total_time=$(FUZZ_TIME))
	$(call fuzz_run_target,arm_chain,$(FUZZ_BUILD)/corpus-long-arm_chain,-max_total_time=$(FUZZ_TIME))
	$(call fuzz_run_target,bridge_seq,$(FUZZ_BUILD)/corpus-long-bridge_seq,-max_total_time=$(FUZZ_TIME))
	$(call fuzz_run_target,sim_ctrl,$(FUZZ_BUILD)/corpus-long-sim_ctrl,-max_total_time=$(FUZZ_TIME))
	$(call fuzz_run_target,arm_ctrl,$(FUZZ_BUILD)/corpus-long-arm_ctrl,-max_total_time=$(FUZZ_TIME))
