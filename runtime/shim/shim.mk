# runtime/shim/: the C++ shim over Eigen (arm kinematics, sr/arm_kin.h). Included by the
# top-level Makefile (`include runtime/shim/shim.mk`), and usable on its own
# (`make -f runtime/shim/shim.mk ...`), hence the ?= defaults, which the top-level
# Makefile's own settings override.
#
#   make shim        build/shim/libsr_arm_kin.a (C interface; link with the C++ runtime
#                    library, e.g. with $(CXX) or -lstdc++, and with -lm), and
#                    build/shim/libsr_arm_kin.so for Python (ctypes)
#   make test-shim   the cmocka tests (test/shim/), the symbol check, then the tests again
#                    under valgrind and built with ASan + UBSan
#
# EIGEN_NO_MALLOC makes any Eigen heap allocation an assertion failure; the symbol check
# and the tests' malloc/new wrappers show that none is even referenced or made.

BUILD       ?= build
CC          ?= cc
CXX         ?= c++
CMOCKA_LIBS ?= $(shell pkg-config --libs cmocka)

SHIM_BUILD    := $(BUILD)/shim
SHIM_INC      := -Iruntime/include -Iruntime/shim/include
SHIM_CXXFLAGS ?= -std=c++17 -O2 -g -fPIC -Wall -Wextra -Wpedantic -Werror -fno-exceptions \
                 -fno-rtti -DEIGEN_NO_MALLOC -isystem /usr/include/eigen3
SHIM_CFLAGS   ?= -std=c11 -ffp-contract=off -O2 -g -Wall -Wextra -Wpedantic -Wundef \
                 -Wdouble-promotion -Wfloat-conversion -Werror
SHIM_SAN      := -O1 -fsanitize=address,undefined -fno-sanitize-recover=all \
                 -fno-omit-frame-pointer
SHIM_SRCS     := $(sort $(wildcard runtime/shim/src/*.cpp))
SHIM_OBJS     := $(patsubst runtime/shim/src/%.cpp,$(SHIM_BUILD)/obj/%.o,$(SHIM_SRCS))
SHIM_LIB      := $(SHIM_BUILD)/libsr_arm_kin.a
SHIM_STATUS   := runtime/src/status/status.c
SHIM_TEST_SRC := test/shim/test_arm_kin.c
SHIM_TEST_INC := $(SHIM_INC) -Itest/model
SHIM_TEST     := $(SHIM_BUILD)/test/test_arm_kin
SHIM_SAN_TEST := $(SHIM_BUILD)/san/test_arm_kin
# The test counts the heap calls made from the test and the shim (test_no_heap).
SHIM_WRAP     := -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free \
                 -Wl,--wrap=_Znwm,--wrap=_Znam,--wrap=_ZdlPv,--wrap=_ZdaPv,--wrap=_ZdlPvm
# Heap, exceptions, RTTI, stdio, process exit: none may be referenced by the shim.
SHIM_FORBIDDEN := malloc|calloc|realloc|free|_Zn[wa]m.*|_Zd[la]Pv.*|__cxa_.*|_ZTI.*|_ZTS.*|__gxx_personality_v0|_Unwind_.*|printf|fprintf|puts|putchar|exit|abort

.PHONY: shim test-shim check-shim-symbols

$(SHIM_BUILD)/obj/%.o: runtime/shim/src/%.cpp
	@mkdir -p $(@D)
	$(CXX) $(SHIM_CXXFLAGS) $(SHIM_INC) -MMD -MP -c $< -o $@

$(SHIM_LIB): $(SHIM_OBJS)
	@rm -f $@
	$(AR) rcs $@ $^

SHIM_SHARED   := $(SHIM_BUILD)/libsr_arm_kin.so

shim: $(SHIM_LIB) $(SHIM_SHARED)

# For Python (ctypes: seamless.domain.letters maps letters into joint space with it).
$(SHIM_BUILD)/pic/status.o: $(SHIM_STATUS)
	@mkdir -p $(@D)
	$(CC) $(SHIM_CFLAGS) -fPIC $(SHIM_INC) -c $< -o $@

$(SHIM_SHARED): $(SHIM_OBJS) $(SHIM_BUILD)/pic/status.o
	$(CXX) -shared -o $@ $^ -lm

$(SHIM_BUILD)/test/status.o: $(SHIM_STATUS)
	@mkdir -p $(@D)
	$(CC) $(SHIM_CFLAGS) $(SHIM_INC) -MMD -MP -c $< -o $@

$(SHIM_BUILD)/test/test_arm_kin.o: $(SHIM_TEST_SRC)
	@mkdir -p $(@D)
	$(CC) $(SHIM_CFLAGS) $(SHIM_TEST_INC) -MMD -MP -c $< -o $@

# Linked by $(CXX): the shim is C++ (libstdc++ also defines the wrapped operator new).
$(SHIM_TEST): $(SHIM_BUILD)/test/test_arm_kin.o $(SHIM_BUILD)/test/status.o $(SHIM_LIB)
	$(CXX) -o $@ $^ $(SHIM_WRAP) $(CMOCKA_LIBS) -lm

# The same test built whole with ASan + UBSan (any report is fatal).
$(SHIM_SAN_TEST): $(SHIM_TEST_SRC) $(SHIM_STATUS) $(SHIM_SRCS) runtime/shim/include/sr/arm_kin.h \
                  runtime/include/sr/status.h test/model/model_test.h
	@mkdir -p $(@D)/obj
	$(CC) $(SHIM_CFLAGS) $(SHIM_SAN) $(SHIM_TEST_INC) -c $(SHIM_TEST_SRC) -o $(@D)/obj/test.o
	$(CC) $(SHIM_CFLAGS) $(SHIM_SAN) $(SHIM_INC) -c $(SHIM_STATUS) -o $(@D)/obj/status.o
	$(CXX) $(SHIM_CXXFLAGS) $(SHIM_SAN) $(SHIM_INC) -c $(SHIM_SRCS) -o $(@D)/obj/arm_kin.o
	$(CXX) $(SHIM_SAN) -o $@ $(@D)/obj/test.o $(@D)/obj/status.o $(@D)/obj/arm_kin.o \
	    $(SHIM_WRAP) $(CMOCKA_LIBS) -lm

-include $(SHIM_OBJS:.o=.d) $(SHIM_BUILD)/test/test_arm_kin.d $(SHIM_BUILD)/test/status.d

check-shim-symbols: $(SHIM_OBJS)
	@bad=$$(nm -u $(SHIM_OBJS) | awk '{print $$NF}' | grep -Ex '$(SHIM_FORBIDDEN)' | sort -u); \
	if [ -n "$$bad" ]; then echo "check-shim-symbols: FAIL, the shim references:" $$bad; \
	exit 1; fi; \
	echo "check-shim-symbols: ok, no heap/exception/RTTI/stdio/exit symbols in" \
	    "$(words $(SHIM_OBJS)) shim object(s)"

test-shim: $(SHIM_LIB) $(SHIM_TEST) $(SHIM_SAN_TEST) check-shim-symbols
	@echo "== $(SHIM_TEST)"; $(SHIM_TEST)
	@SR_TEST_CASES=200 valgrind -q --error-exitcode=1 --leak-check=full $(SHIM_TEST) \
	    > /dev/null && echo "valgrind: ok, $(SHIM_TEST) clean"
	@$(SHIM_SAN_TEST) > /dev/null && echo "asan+ubsan: ok, $(SHIM_SAN_TEST) clean"
