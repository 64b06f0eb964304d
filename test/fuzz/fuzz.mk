# test/fuzz/: libFuzzer on the runtime's decoders of outside input. Included by the
# top-level Makefile; paths relative to the repository.
#   make test-fuzz   the plan fuzzer, bounded: FUZZ_RUNS inputs or 20 s, whichever first, from
#                    the seed corpus alone (part of make test)
#   make fuzz        the same for FUZZ_TIME s (600), on a corpus kept in build/fuzz/corpus-long
# fuzz_plan is built with clang, -fsanitize=fuzzer,address,undefined, from the sources (the
# runtime core, the binding tables, the bridge, and the generated LCM C), not from the gcc
# objects. The seeds are written by a small C program at build time: nothing binary is
# committed. Crash inputs, if any, land in build/fuzz/ (-artifact_prefix).

FUZZ_BUILD    := $(BUILD)/fuzz
FUZZ_CC       := clang
FUZZ_SAN      := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# The gcc builds are the lint (-Werror); clang's own extra warnings (it calls INFINITY in a
# double a float promotion) are shown here but do not stop the fuzzer.
FUZZ_CFLAGS   := $(CSTD) -O1 -g $(filter-out -Werror,$(WARN)) -Wno-double-promotion $(FUZZ_SAN) \
                 -fsanitize=fuzzer-no-link
FUZZ_SRCS     := $(RT_CORE_SRCS) $(RT_MODEL_SRCS) $(RT_BINDING_SRCS) runtime/src/bridge/bridge.c \
                 test/fuzz/fuzz_plan.c
FUZZ_OBJS     := $(patsubst %.c,$(FUZZ_BUILD)/obj/%.o,$(FUZZ_SRCS))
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

$(FUZZ_PLAN): $(FUZZ_OBJS) $(FUZZ_LCM_LIB)
	$(FUZZ_CC) $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $(FUZZ_OBJS) $(FUZZ_LCM_LIB) $(LCM_LIBS) -lm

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

test-fuzz: $(FUZZ_PLAN) $(FUZZ_SEEDS)
	@rm -rf $(FUZZ_BUILD)/corpus-test
	$(call fuzz_run,$(FUZZ_BUILD)/corpus-test,-runs=$(FUZZ_RUNS) -max_total_time=20)

fuzz: $(FUZZ_PLAN) $(FUZZ_SEEDS)
	$(call fuzz_run,$(FUZZ_BUILD)/corpus-long,-max_total_time=$(FUZZ_TIME))
