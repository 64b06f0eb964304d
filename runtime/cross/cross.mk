# make cross: the runtime core (refiner, executor, models, controllers; not the LCM bridge)
# for a Cortex-M4 with arm-none-eabi-gcc at -Os, and its flash and static RAM.
# Included by the top-level Makefile. The toolchain is not part of `make deps` (it is
# 1.9 GB): `make deps-cross` installs it from Debian.
#
#   core  the core's objects alone: what the runtime adds to any firmware
#   image runtime/cross/image.c linked with --gc-sections against newlib-nano: the core as
#         a controller keeps it, one executor (with its refiner workspace) in static
#         memory, and the libc and libm code it pulls in (soft double: the M4's FPU is
#         single precision)

CROSS_CC      := arm-none-eabi-gcc
CROSS_SIZE    := arm-none-eabi-size
CROSS_NM      := arm-none-eabi-nm
CROSS_BUILD   := $(BUILD)/cross
CROSS_ARCH    := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
CROSS_CFLAGS  := $(CSTD) -Os $(WARN) -Wconversion -Wmissing-prototypes $(CROSS_ARCH) \
                 -ffunction-sections -fdata-sections -fstack-usage -Iruntime/include \
                 -Iruntime/internal -Iruntime/models
CROSS_SRCS    := $(sort $(foreach m,$(RT_MODULES),$(wildcard runtime/src/$(m)/*.c))) \
                 $(RT_MODEL_SRCS) $(RT_BINDING_SRCS)
CROSS_OBJS    := $(patsubst %.c,$(CROSS_BUILD)/obj/%.o,$(CROSS_SRCS))
CROSS_IMAGE   := $(CROSS_BUILD)/sr_image.elf
CROSS_FLASH_MAX := 65536
CROSS_RAM_MAX   := 32768
CROSS_PKGS    := gcc-arm-none-eabi libnewlib-arm-none-eabi

.PHONY: cross deps-cross

deps-cross:
	@missing=""; for p in $(CROSS_PKGS); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || \
	    missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing; fi

$(CROSS_BUILD)/obj/%.o: %.c | deps-cross
	@mkdir -p $(@D)
	$(CROSS_CC) $(CROSS_CFLAGS) -MMD -MP -c $< -o $@

-include $(CROSS_OBJS:.o=.d) $(CROSS_BUILD)/obj/runtime/cross/image.d

$(CROSS_IMAGE): $(CROSS_BUILD)/obj/runtime/cross/image.o $(CROSS_OBJS)
	$(CROSS_CC) $(CROSS_ARCH) -Os --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections \
	    -o $@ $^ -lm

# Flash: code, constants and the initial values of data; static RAM: data and bss (no
# heap: the image must not link malloc); and the three largest stack frames of the core.
cross: $(CROSS_IMAGE)
	@$(CROSS_SIZE) -t $(CROSS_OBJS) | tail -1 | awk '{ \
	    printf "cross core (%d objects, arm-none-eabi -Os, Cortex-M4):\n", $(words $(CROSS_OBJS)); \
	    printf "  flash %6d B (%.1f KiB)   static RAM %6d B\n", $$1 + $$2, ($$1 + $$2) / 1024, $$2 + $$3 }'
	@$(CROSS_SIZE) $(CROSS_IMAGE) | tail -1 | awk '{ \
	    flash = $$1 + $$2; ram = $$2 + $$3; \
	    printf "cross image (core + one executor + newlib-nano, --gc-sections):\n"; \
	    printf "  flash %6d B (%.1f KiB of %d)   static RAM %6d B (%.1f KiB of %d)\n", \
	        flash, flash / 1024, $(CROSS_FLASH_MAX) / 1024, ram, ram / 1024, $(CROSS_RAM_MAX) / 1024; \
	    ok = flash <= $(CROSS_FLASH_MAX) && ram <= $(CROSS_RAM_MAX); \
	    printf "  goal flash <= 64 KiB, static RAM <= 32 KiB: %s\n", ok ? "met" : "NOT met" }'
	@cat $(CROSS_BUILD)/obj/runtime/src/*/*.su | sort -t'	' -k2 -n -r | head -3 | \
	    awk -F'\t' '{ n = split($$1, f, ":"); printf "  stack frame %6d B  %s\n", $$2, f[n] }'
	@if $(CROSS_NM) $(CROSS_IMAGE) | grep -qwE "malloc|_malloc_r|free|_free_r"; then \
	    echo "cross image: links the heap (malloc/free)"; exit 1; \
	else echo "  heap: none linked (no malloc/free in the image)"; fi
