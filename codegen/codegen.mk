# codegen/: action models, from training rows to C. Included by the top-level Makefile
# (`include codegen/codegen.mk`), and usable on its own (`make -f codegen/codegen.mk ...`),
# hence the ?= defaults, which the top-level Makefile's own settings override.
#
#   make model-lib     build/model/libsr_model.so  features + evaluator, for Python (ctypes)
#   make test-models   cmocka tests of features and evaluator (also under ASan+UBSan and
#                      valgrind); make test-models-python: pytest of learner and codegen
#                      (golden file, byte-identical regeneration, C == Python bit for bit)
#   make bench-models  build/bin/bench_model: ns per prediction, features included, against
#                      a baseline measured in the same run
#
# The tests and the benchmark use models trained on the synthetic navigation set
# (offline/seamless/learn/synthetic.py), generated into build/model/gen/, never into
# runtime/models/: the committed models come from babbling logs (`make models`).

BUILD       ?= build
PY          ?= .venv/bin/python
CFLAGS_CORE ?= -std=c11 -ffp-contract=off -O3 -g -fPIC -Wall -Wextra -Wpedantic -Wundef \
               -Wdouble-promotion -Wfloat-conversion -Werror -Wconversion -Wmissing-prototypes
CMOCKA_LIBS ?= $(shell pkg-config --libs cmocka)

MODEL_BUILD   := $(BUILD)/model
# The planned transforms call the controllers' estimate (sr/features.h): actions and config.
MODEL_SRCS    := $(sort $(wildcard runtime/src/features/*.c runtime/src/model/*.c \
                                   runtime/src/actions/*.c) runtime/src/config/config.c)
MODEL_OBJS    := $(patsubst runtime/src/%.c,$(MODEL_BUILD)/obj/%.o,$(MODEL_SRCS))
MODEL_LIB     := $(MODEL_BUILD)/libsr_model.so
MODEL_GEN     := $(MODEL_BUILD)/gen
MODEL_GEN_STAMP := $(MODEL_GEN)/.stamp
MODEL_PY_SRCS := $(wildcard offline/seamless/learn/modeltree.py codegen/seamless_codegen/*.py \
                   offline/seamless/learn/train.py offline/seamless/learn/synthetic.py \
                   offline/seamless/learn/features.py)
MODEL_TESTS   := features model generated
MODEL_TEST_BINS := $(foreach t,$(MODEL_TESTS),$(MODEL_BUILD)/test/test_$(t))
MODEL_INC     := -Iruntime/include -Iruntime/internal
MODEL_BENCH   := $(BUILD)/bin/bench_model

.PHONY: model-lib test-models test-models-python bench-models

$(MODEL_BUILD)/obj/%.o: runtime/src/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) $(MODEL_INC) -MMD -MP -c $< -o $@

$(MODEL_LIB): $(MODEL_OBJS)
	$(CC) -shared -o $@ $^ -lm

model-lib: $(MODEL_LIB)

# Synthetic models of the soccer actions (test data only), made by the real pipeline.
$(MODEL_GEN_STAMP): $(MODEL_LIB) $(MODEL_PY_SRCS)
	@mkdir -p $(MODEL_GEN)
	SEAMLESS_MODEL_LIB=$(MODEL_LIB) $(PY) -m seamless.learn.train --synthetic 750 --seed 1 \
	    --out $(MODEL_GEN)
	@touch $@

$(MODEL_BUILD)/gen-obj/%.o: $(MODEL_GEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) $(MODEL_INC) -I$(MODEL_GEN) -c $(MODEL_GEN)/$*.c -o $@

MODEL_GEN_NAMES := sr_model_approach_ball sr_model_dribble_ball sr_model_go_to_pose sr_models
MODEL_GEN_SRCS := $(foreach n,$(MODEL_GEN_NAMES),$(MODEL_GEN)/$(n).c)
MODEL_GEN_OBJS := $(foreach n,$(MODEL_GEN_NAMES),$(MODEL_BUILD)/gen-obj/$(n).o)

$(MODEL_BUILD)/test/%.o: test/model/%.c $(MODEL_GEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) $(MODEL_INC) -I$(MODEL_GEN) -MMD -MP -c $< -o $@

$(MODEL_BUILD)/test/test_%: $(MODEL_BUILD)/test/test_%.o $(MODEL_OBJS) $(MODEL_GEN_OBJS)
	$(CC) -o $@ $< $(MODEL_OBJS) $(MODEL_GEN_OBJS) $(CMOCKA_LIBS) -lm

-include $(MODEL_OBJS:.o=.d) $(MODEL_TEST_BINS:=.d)

# The same tests built whole with ASan + UBSan (any report is fatal).
MODEL_SAN_BINS := $(foreach t,$(MODEL_TESTS),$(MODEL_BUILD)/san/test_$(t))
$(MODEL_BUILD)/san/test_%: test/model/test_%.c test/model/model_test.h $(MODEL_SRCS) \
                           $(MODEL_GEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) -O1 -fsanitize=address,undefined -fno-sanitize-recover=all \
	    -fno-omit-frame-pointer $(MODEL_INC) -I$(MODEL_GEN) -o $@ $< $(MODEL_SRCS) \
	    $(MODEL_GEN_SRCS) $(CMOCKA_LIBS) -lm

test-models: $(MODEL_LIB) $(MODEL_TEST_BINS) $(MODEL_SAN_BINS)
	@set -e; for t in $(MODEL_TEST_BINS); do echo "== $$t"; $$t; done
	@set -e; for t in $(MODEL_SAN_BINS); do $$t > /dev/null; done; \
	echo "asan+ubsan: ok, $(words $(MODEL_SAN_BINS)) model test programs clean"
	@set -e; for t in $(MODEL_TEST_BINS); do \
	    SR_TEST_CASES=500 valgrind -q --error-exitcode=1 --leak-check=full $$t > /dev/null; \
	done; echo "valgrind: ok, $(words $(MODEL_TEST_BINS)) model test programs clean"

# The learner's and the generator's pytest files run with the other Python tests
# (test-python); this runs just them.
test-models-python: $(MODEL_LIB)
	SEAMLESS_MODEL_LIB=$(MODEL_LIB) $(PY) -m pytest -q test/python/test_features.py \
	    test/python/test_modeltree.py test/python/test_codegen.py

# The benchmark measures the shipped models (runtime/models/), built with the runtime's
# flags; clock_gettime needs POSIX.
SHIPPED_MODEL_SRCS := $(sort $(wildcard runtime/models/*.c))
$(MODEL_BENCH): test/model/bench_model.c $(MODEL_OBJS) $(SHIPPED_MODEL_SRCS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) -D_POSIX_C_SOURCE=200809L $(MODEL_INC) -Iruntime/models -o $@ $< \
	    $(MODEL_OBJS) $(SHIPPED_MODEL_SRCS) -lm

bench-models: $(MODEL_BENCH)
	$(MODEL_BENCH)
	SEAMLESS_MODEL_LIB=$(MODEL_LIB) $(PY) -m seamless.study.bench_models
