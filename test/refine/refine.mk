# test/refine/: the refiner's tests and benchmark. Included by the top-level Makefile
# (`include test/refine/refine.mk`); paths relative to the repository.
#   make test-refine    cmocka tests of runtime/src/refine (options, problems, determinism,
#                       budget, deadline, both strategies on known optima, sr_refine_chain,
#                       no heap: malloc & co. wrapped and counted; the benchmark's branch
#                       and bound, bnb.h), then the same tests built with ASan + UBSan, and
#                       under valgrind
#   make bench-refine   build/bin/bench_refine: optimality gap (against the exact optimum on
#                       the soccer chain) and wall time against NLopt, build/bench/refine.json
# The core library comes from runtime/runtime.mk; NLopt is linked into the benchmark only.

REFINE_BUILD  := $(BUILD)/refine
REFINE_CORE   := $(or $(RT_CORE_LIB),$(BUILD)/runtime/libsr_core.a)
REFINE_INC    := -Iruntime/include -Iruntime/internal -Iruntime/models -Itest/refine -Itest/model -Itest/unit
REFINE_TEST   := $(REFINE_BUILD)/test_refine
REFINE_BENCH  := $(BUILD)/bin/bench_refine
REFINE_SAN    := $(REFINE_BUILD)/san/test_refine
# The core's sources, for the sanitizer build (runtime/runtime.mk's modules).
REFINE_CORE_SRCS := $(sort $(foreach m,$(or $(RT_MODULES),status config clock log chain \
                        actions exec features model refine),$(wildcard runtime/src/$(m)/*.c)) \
                        $(wildcard runtime/models/*.c) $(wildcard runtime/bindings/*.c))
REFINE_CORE_HDRS := $(wildcard runtime/include/sr/*.h runtime/internal/sr_internal/*.h \
                        runtime/src/*/*.h runtime/models/*.h runtime/bindings/*.h)
# Every allocation of the test program's own objects and of the core goes through a
# counting wrapper (test_refine.c); the refiner must make none.
REFINE_WRAP   := -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free
NLOPT_CFLAGS   = $(shell pkg-config --cflags nlopt)
NLOPT_LIBS     = $(shell pkg-config --libs nlopt)

.PHONY: test-refine bench-refine

$(REFINE_BUILD)/test_refine.o: test/refine/test_refine.c test/refine/refine_problems.h test/refine/bnb.h
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_BASE) $(REFINE_INC) -MMD -MP -c $< -o $@

$(REFINE_TEST): $(REFINE_BUILD)/test_refine.o $(REFINE_CORE)
	$(CC) -o $@ $< $(REFINE_CORE) $(REFINE_WRAP) $(CMOCKA_LIBS) -lm

# The tests and the whole core built with ASan + UBSan; any report is fatal.
$(REFINE_SAN): test/refine/test_refine.c test/refine/refine_problems.h test/refine/bnb.h $(REFINE_CORE_SRCS) \
               $(REFINE_CORE_HDRS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_BASE) -O1 -fsanitize=address,undefined -fno-sanitize-recover=all \
	    -fno-omit-frame-pointer $(REFINE_INC) -o $@ $< $(REFINE_CORE_SRCS) $(REFINE_WRAP) \
	    $(CMOCKA_LIBS) -lm

# clock_gettime needs POSIX; the benchmark alone.
$(REFINE_BUILD)/bench_refine.o: test/refine/bench_refine.c test/refine/refine_problems.h test/refine/bnb.h
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_BASE) -D_POSIX_C_SOURCE=200809L $(NLOPT_CFLAGS) $(REFINE_INC) -MMD -MP \
	    -c $< -o $@

$(REFINE_BENCH): $(REFINE_BUILD)/bench_refine.o $(REFINE_CORE)
	@mkdir -p $(@D)
	$(CC) -o $@ $< $(REFINE_CORE) $(NLOPT_LIBS) -lm

-include $(wildcard $(REFINE_BUILD)/*.d)

test-refine: $(REFINE_TEST) $(REFINE_SAN)
	$(REFINE_TEST)
	$(REFINE_SAN) > /dev/null
	@echo "asan+ubsan: ok, $(REFINE_SAN) clean"
	SR_TEST_CASES=8 valgrind -q --error-exitcode=1 --leak-check=full \
	    --errors-for-leak-kinds=definite $(REFINE_TEST) > /dev/null
	@echo "valgrind: ok, $(REFINE_TEST) clean"

bench-refine: $(REFINE_BENCH)
	@mkdir -p $(BUILD)/bench
	$(REFINE_BENCH) $(BUILD)/bench/refine.json
