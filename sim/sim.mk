# Simulator: the ODE soccer world and its LCM plant `sr_sim`, the ODE arm world and its
# plant `sr_sim_arm`, the measurement program `sim_measure` and the cmocka tests in test/sim/
# (docs/simulator.md).
#   make sim        build/bin/sr_sim, build/bin/sr_sim_arm and build/bin/sim_measure
#   make test-sim   build and run the simulator tests
.PHONY: sim test-sim sim-measure

SIM_DIR      := sim
SIM_OBJ      := $(BUILD)/sim/obj
SIM_BIN      := $(BUILD)/bin
# _DEFAULT_SOURCE: M_PI, clock_gettime and select under -std=c11.
SIM_CFLAGS    = $(CFLAGS_BASE) -D_DEFAULT_SOURCE $(ODE_CFLAGS) $(LCM_CFLAGS) \
                -I$(LCM_C_DIR) -I$(SIM_DIR)
SIM_WORLD_SRCS := $(SIM_DIR)/diff_drive.c $(SIM_DIR)/soccer_world.c $(SIM_DIR)/soccer_trials.c
# The plant loop and its LCM plumbing, which both plants run.
SIM_LOOP_SRCS  := $(SIM_DIR)/plant_loop.c $(SIM_DIR)/lcm_bus.c
SIM_PLANT_SRCS := $(SIM_DIR)/plant.c $(SIM_DIR)/sim_rng.c $(SIM_LOOP_SRCS)
SIM_ARM_SRCS   := $(SIM_DIR)/arm_world.c $(SIM_DIR)/arm_plant.c $(SIM_LOOP_SRCS)
SIM_WORLD_OBJS  = $(patsubst $(SIM_DIR)/%.c,$(SIM_OBJ)/%.o,$(SIM_WORLD_SRCS))
SIM_PLANT_OBJS  = $(patsubst $(SIM_DIR)/%.c,$(SIM_OBJ)/%.o,$(SIM_PLANT_SRCS))
SIM_ARM_OBJS    = $(patsubst $(SIM_DIR)/%.c,$(SIM_OBJ)/%.o,$(SIM_ARM_SRCS))
SIM_HEADERS    := $(wildcard $(SIM_DIR)/*.h)
SIM_LIBS        = $(ODE_LIBS) -lm
SIM_LCM_LIBS    = $(LCM_LIB) $(LCM_LIBS)

sim: $(SIM_BIN)/sr_sim $(SIM_BIN)/sr_sim_arm $(SIM_BIN)/sim_measure

$(SIM_OBJ)/%.o: $(SIM_DIR)/%.c $(SIM_HEADERS) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(SIM_CFLAGS) -c $< -o $@

# The arm checks its period against the runtime's (sr/config.h).
$(SIM_OBJ)/arm_world.o: SIM_CFLAGS += -Iruntime/include
$(SIM_OBJ)/arm_world.o: runtime/include/sr/config.h

$(SIM_BIN)/sr_sim_arm: $(SIM_OBJ)/arm_main.o $(SIM_OBJ)/plant_main.o $(SIM_ARM_OBJS) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(filter %.o,$^) $(SIM_LCM_LIBS) $(SIM_LIBS) -o $@

$(SIM_BIN)/sr_sim: $(SIM_OBJ)/main.o $(SIM_OBJ)/plant_main.o $(SIM_PLANT_OBJS) $(SIM_WORLD_OBJS) \
                  $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(filter %.o,$^) $(SIM_LCM_LIBS) $(SIM_LIBS) -o $@

$(SIM_BIN)/sim_measure: $(SIM_OBJ)/measure.o $(SIM_PLANT_OBJS) $(SIM_WORLD_OBJS) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(filter %.o,$^) $(SIM_LCM_LIBS) $(SIM_LIBS) -o $@

# Prints the dribbler limits and the real-time factor quoted in docs/dribbler.md and
# docs/simulator.md (no network: the plant round trip runs over memq://).
sim-measure: $(SIM_BIN)/sim_measure
	$(SIM_BIN)/sim_measure --robot roller
	$(SIM_BIN)/sim_measure --robot guide

# ---- tests ----------------------------------------------------------------------------------
SIM_TEST_DIR   := test/sim
SIM_TEST_OBJ   := $(BUILD)/test/sim
SIM_TEST_NAMES := test_diff_drive test_soccer_world test_dribbler test_plant
SIM_ARM_TEST_NAMES := test_arm_world test_arm_plant
SIM_ARM_TESTS   = $(addprefix $(SIM_TEST_OBJ)/,$(SIM_ARM_TEST_NAMES))
SIM_TESTS       = $(addprefix $(SIM_TEST_OBJ)/,$(SIM_TEST_NAMES)) $(SIM_ARM_TESTS)
SIM_TEST_HEADERS := $(wildcard $(SIM_TEST_DIR)/*.h)

$(SIM_TEST_OBJ)/%: $(SIM_TEST_DIR)/%.c $(SIM_TEST_HEADERS) $(SIM_PLANT_OBJS) $(SIM_WORLD_OBJS) $(SIM_HEADERS) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(SIM_CFLAGS) $< $(SIM_PLANT_OBJS) $(SIM_WORLD_OBJS) $(SIM_LCM_LIBS) \
	    $(CMOCKA_LIBS) $(SIM_LIBS) -o $@

$(SIM_ARM_TESTS): $(SIM_TEST_OBJ)/%: $(SIM_TEST_DIR)/%.c $(SIM_TEST_HEADERS) $(SIM_ARM_OBJS) $(SIM_HEADERS) $(LCM_LIB)
	@mkdir -p $(@D)
	$(CC) $(SIM_CFLAGS) $< $(SIM_ARM_OBJS) $(SIM_LCM_LIBS) $(CMOCKA_LIBS) $(SIM_LIBS) -o $@

# The plant tests use memq:// (in-process), so no test here opens a network socket.
test-sim: $(SIM_TESTS)
	@set -e; for t in $(SIM_TESTS); do echo "== $$t"; $$t; done
