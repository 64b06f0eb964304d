# runtime/: the C runtime. Included by the top-level Makefile, paths relative to the repo.
#   make runtime        build/runtime/libsr_core.a    the core, no LCM, no heap
#                       build/runtime/libsr_runtime.so the core for Python ctypes, and
#                                                      sr_limit (sr/limits.h)
#                       build/bin/sr_runtime           bridge + main, liblcm linked dynamically
#   make test-runtime   cmocka tests, the no-heap check on the core, the tests under valgrind,
#                       the plan, arm executor and bridge tests built whole with ASan + UBSan

RT_BUILD      := $(BUILD)/runtime
RT_MODULES    := status config clock log chain actions exec features model refine plan reach \
                 arm_exec
# The generated action models (runtime/models/, `make models`) are part of the core.
RT_MODEL_SRCS := $(sort $(wildcard runtime/models/*.c))
# So are the generated binding tables of the plan module (runtime/bindings/, `seamless
# bindings`): one table per domain and their list sr_bindings_all, data the application
# hands to sr_plan_registry_init (the core never calls into generated code).
RT_BINDING_SRCS := $(sort $(wildcard runtime/bindings/*.c))
RT_CORE_SRCS  := $(sort $(foreach m,$(RT_MODULES),$(wildcard runtime/src/$(m)/*.c)))
RT_CORE_OBJS  := $(patsubst runtime/src/%.c,$(RT_BUILD)/obj/%.o,$(RT_CORE_SRCS)) \
                 $(patsubst runtime/models/%.c,$(RT_BUILD)/obj/models/%.o,$(RT_MODEL_SRCS)) \
                 $(patsubst runtime/bindings/%.c,$(RT_BUILD)/obj/bindings/%.o,$(RT_BINDING_SRCS))
RT_CORE_LIB   := $(RT_BUILD)/libsr_core.a
# The limits by name are for the Python side's checks: in the shared library, not the core.
RT_LIMITS_OBJ := $(RT_BUILD)/obj/limits/limits.o
RT_SHARED     := $(RT_BUILD)/libsr_runtime.so
RT_BIN        := $(BUILD)/bin/sr_runtime
RT_BRIDGE_OBJ := $(RT_BUILD)/obj/bridge/bridge.o
RT_MAIN_OBJ   := $(RT_BUILD)/obj/bridge/main.o
# Headers more than one module (or a test) needs, outside the public runtime/include: an
# application compiles against runtime/include alone and cannot reach them.
RT_INTERNAL   := runtime/internal
RT_INC        := -Iruntime/include -I$(RT_INTERNAL) -Iruntime/models -Iruntime/bindings
# The generated LCM headers are not ours: -isystem keeps our warnings off them.
RT_LCM_INC    := -isystem $(LCM_C_DIR) $(LCM_CFLAGS)

.PHONY: runtime test-runtime check-runtime-heap
runtime: $(RT_CORE_LIB) $(RT_SHARED) $(RT_BIN)

$(RT_BUILD)/obj/%.o: runtime/src/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) $(RT_INC) -MMD -MP -c $< -o $@

$(RT_BUILD)/obj/models/%.o: runtime/models/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) $(RT_INC) -MMD -MP -c $< -o $@

$(RT_BUILD)/obj/bindings/%.o: runtime/bindings/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) $(RT_INC) -MMD -MP -c $< -o $@

$(RT_BRIDGE_OBJ): runtime/src/bridge/bridge.c $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_CORE) $(RT_INC) $(RT_LCM_INC) -MMD -MP -c $< -o $@

$(RT_MAIN_OBJ): runtime/src/bridge/main.c $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_BASE) -D_POSIX_C_SOURCE=200809L $(RT_INC) $(RT_LCM_INC) -MMD -MP -c $< -o $@

$(RT_CORE_LIB): $(RT_CORE_OBJS)
	@rm -f $@ && ar rcs $@ $^

$(RT_SHARED): $(RT_CORE_OBJS) $(RT_LIMITS_OBJ)
	$(CC) -shared -o $@ $^ -lm

$(RT_BIN): $(RT_MAIN_OBJ) $(RT_BRIDGE_OBJ) $(RT_CORE_LIB) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) -o $@ $(RT_MAIN_OBJ) $(RT_BRIDGE_OBJ) $(RT_CORE_LIB) $(LCM_LIB) $(LCM_LIBS) -lm

-include $(RT_CORE_OBJS:.o=.d) $(RT_LIMITS_OBJ:.o=.d) $(RT_BRIDGE_OBJ:.o=.d) $(RT_MAIN_OBJ:.o=.d)

# ---- tests ----------------------------------------------------------------------------
RT_TEST_DIR   := test/unit
RT_TESTS      := status config limits chain actions exec exec_refine plan reach arm_exec bridge
RT_TEST_BINS  := $(foreach t,$(RT_TESTS),$(RT_BUILD)/test/test_$(t))
RT_TEST_CFLAGS := $(CFLAGS_BASE) $(RT_INC) -I$(RT_TEST_DIR) -MMD -MP
RT_PLANT_OBJ  := $(RT_BUILD)/test/plant.o

$(RT_BUILD)/test/%.o: $(RT_TEST_DIR)/%.c
	@mkdir -p $(@D)
	$(CC) $(RT_TEST_CFLAGS) $(RT_LCM_INC) -c $< -o $@

$(RT_BUILD)/test/test_bridge.o: $(LCM_LIB)

$(RT_BUILD)/test/test_%: $(RT_BUILD)/test/test_%.o $(RT_PLANT_OBJ) $(RT_CORE_LIB)
	$(CC) -o $@ $< $(RT_PLANT_OBJ) $(RT_CORE_LIB) $(CMOCKA_LIBS) -lm

$(RT_BUILD)/test/test_limits: $(RT_BUILD)/test/test_limits.o $(RT_LIMITS_OBJ) $(RT_CORE_LIB)
	$(CC) -o $@ $< $(RT_LIMITS_OBJ) $(RT_CORE_LIB) $(CMOCKA_LIBS) -lm

$(RT_BUILD)/test/test_bridge: $(RT_BUILD)/test/test_bridge.o $(RT_PLANT_OBJ) $(RT_BRIDGE_OBJ) \
                              $(RT_CORE_LIB) $(LCM_LIB)
	$(CC) -o $@ $< $(RT_PLANT_OBJ) $(RT_BRIDGE_OBJ) $(RT_CORE_LIB) $(LCM_LIB) $(LCM_LIBS) \
	    $(CMOCKA_LIBS) -lm

-include $(wildcard $(RT_BUILD)/test/*.d)

# The plan, arm executor and bridge tests built whole with ASan + UBSan (the core from its
# sources, the generated LCM code from build/lcm); any report is fatal.
RT_SAN_TESTS  := plan arm_exec bridge
RT_SAN_BINS   := $(foreach t,$(RT_SAN_TESTS),$(RT_BUILD)/san/test_$(t))
RT_SAN_FLAGS  := $(CFLAGS_BASE) -O1 -fsanitize=address,undefined -fno-sanitize-recover=all \
                 -fno-omit-frame-pointer $(RT_INC) -I$(RT_TEST_DIR)
RT_SAN_SRCS   := $(RT_CORE_SRCS) $(RT_MODEL_SRCS) $(RT_BINDING_SRCS)
RT_SAN_HDRS   := $(wildcard runtime/include/sr/*.h $(RT_INTERNAL)/sr_internal/*.h runtime/src/*/*.h \
                   runtime/models/*.h runtime/bindings/*.h $(RT_TEST_DIR)/*.h)

# Any other test: its source, the test plant and the core.
$(RT_BUILD)/san/test_%: $(RT_TEST_DIR)/test_%.c $(RT_TEST_DIR)/plant.c $(RT_SAN_SRCS) $(RT_SAN_HDRS)
	@mkdir -p $(@D)
	$(CC) $(RT_SAN_FLAGS) -o $@ $< $(RT_TEST_DIR)/plant.c $(RT_SAN_SRCS) $(CMOCKA_LIBS) -lm

$(RT_BUILD)/san/test_bridge: $(RT_TEST_DIR)/test_bridge.c $(RT_TEST_DIR)/plant.c \
                             runtime/src/bridge/bridge.c $(RT_SAN_SRCS) $(RT_SAN_HDRS) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(RT_SAN_FLAGS) $(RT_LCM_INC) -o $@ $< $(RT_TEST_DIR)/plant.c \
	    runtime/src/bridge/bridge.c $(RT_SAN_SRCS) $(LCM_LIB) $(LCM_LIBS) $(CMOCKA_LIBS) -lm

# The core must not reach the heap, print, or end the process: it runs in a controller's
# fixed memory and reports through status codes and the log sink (docs/runtime.md). No
# object may reference these symbols (operator new under its mangled names).
# Also assert (glibc's __assert_fail), the fortified printf family (__printf_chk,
# __fprintf_chk, __vsnprintf_chk, ...), _exit/_Exit/quick_exit, and the setjmp/longjmp family.
RT_FORBIDDEN := malloc|calloc|realloc|free|_Znwm|_Znam|_ZnwmRKSt9nothrow_t|_ZnamRKSt9nothrow_t|v?f?printf|v?dprintf|puts|fputs|putchar|fputc|putc|fwrite|perror|exit|_exit|_Exit|quick_exit|abort|__assert_fail|__assert_perror_fail|__assert|__.*printf_chk|__.*printf|(_|__|sig|__sig)?setjmp|(_|__|sig)?longjmp|__longjmp_chk
# sr_limit is not in the core, but keeps its rules all the same.
check-runtime-heap: $(RT_CORE_OBJS) $(RT_LIMITS_OBJ)
	@bad=$$(nm -u $(RT_CORE_OBJS) $(RT_LIMITS_OBJ) | awk '{print $$NF}' | grep -Ex '$(RT_FORBIDDEN)' | sort -u); \
	if [ -n "$$bad" ]; then echo "check-runtime-heap: FAIL, the core references:" $$bad; exit 1; fi; \
	echo "check-runtime-heap: ok, no heap/stdio/exit symbols in $(words $(RT_CORE_OBJS)) core objects and the limits"
	@$(MAKE) --no-print-directory check-runtime-heap-probe

# The check itself: the probe references assert, the fortified printf family, _exit, _Exit,
# setjmp/longjmp, abort, exit and the heap; each must be caught.
RT_PROBE_OBJ := $(RT_BUILD)/probe/forbidden_probe.o
RT_PROBE_EXPECT := __assert_fail __printf_chk __fprintf_chk __snprintf_chk _exit _Exit _setjmp \
                   __longjmp_chk abort exit malloc free
$(RT_PROBE_OBJ): test/unit/forbidden_probe.c
	@mkdir -p $(@D)
	$(CC) -std=c11 -O2 -D_FORTIFY_SOURCE=2 -D_DEFAULT_SOURCE -c $< -o $@
.PHONY: check-runtime-heap-probe
check-runtime-heap-probe: $(RT_PROBE_OBJ)
	@found=$$(nm -u $(RT_PROBE_OBJ) | awk '{print $$NF}' | grep -Ex '$(RT_FORBIDDEN)' | sort -u | tr '\n' ' '); \
	for s in $(RT_PROBE_EXPECT); do \
	    case " $$found " in *" $$s "*) ;; *) \
	        nm -u $(RT_PROBE_OBJ); echo "check-runtime-heap: FAIL, the list misses $$s"; exit 1;; esac; \
	done; echo "check-runtime-heap: the list catches the probe's $(words $(RT_PROBE_EXPECT)) forbidden symbols"

test-runtime: runtime $(RT_TEST_BINS) $(RT_SAN_BINS) check-runtime-heap
	@set -e; for t in $(RT_TEST_BINS); do echo "== $$t"; $$t; done
	@set -e; for t in $(RT_SAN_BINS); do $$t > /dev/null; done; \
	echo "asan+ubsan: ok, $(words $(RT_SAN_BINS)) test programs clean"
	@set -e; for t in $(RT_TEST_BINS); do echo "== valgrind $$t"; \
	    SR_TEST_CASES=16 valgrind -q --error-exitcode=1 --leak-check=full \
	        --errors-for-leak-kinds=definite $$t > /dev/null; done; \
	echo "valgrind: ok, $(words $(RT_TEST_BINS)) test programs clean"
