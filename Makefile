# Cassie compliant-walking firmware — the one build file (GNU make, no CMake).
#
#   make deps         install the missing Debian packages (idempotent; root on Debian bookworm)
#   make host         host programs under build/host/
#   make target       bare-metal Cortex-M7 image, heap-symbol check, sizes and stack report
#   make target-run   boot the image in QEMU (mps2-an500), print task statistics, exit 0
#   make test         build and run every test suite, plain and with ASan/UBSan
#   make bench        benchmarks (callgrind instruction counts, µs per tick) -> build/bench/
#   make sim          the closed-loop host simulation of every scenario -> build/sim/
#   make video        an MP4 of a scenario, rendered headless (OSMesa) -> build/video/
#   make fuzz         coverage-guided fuzzing (libFuzzer, ASan+UBSan) of every parser of external
#                     bytes (tools/fuzz.sh: UDP decoders, firmware input, scenario parser, sim
#                     server datagrams, command lines), 60 s each
#   make fuzz-long    the UDP decoders for 10^7 executions
#   make clean        remove build/
#
# Source sets are discovered from the layout (README "Layout"), so adding a file never needs an
# edit here:
#   algorithms/ firmware/ gaits/*.cpp hal/<fw-grade>/   firmware-grade: no heap, no exceptions, no RTTI
#   hal/target/                                         bare-metal backend (target only)
#   hal/<backend>/                                      one static library per backend
#   host_sim/ (apps in host_sim/apps/NAME.cpp)          host-only, links MuJoCo
#   tests/                                              CppUTest suites mirroring the source tree
#
# Every object depends order-only on `deps`, so `make -j2 test` on a fresh machine installs first.

SHELL := /bin/bash
.DEFAULT_GOAL := host
.SUFFIXES:
.DELETE_ON_ERROR:
.SECONDARY:

BUILD := build
# Compile lines are echoed in short form; `make V=1` shows the full commands.
ifeq ($(V),1)
Q :=
L :=
else
Q = @echo "  CXX  $@";
L = @echo "  LD   $@";
endif

# ---------------------------------------------------------------------------------------------
# Flags
# ---------------------------------------------------------------------------------------------
CXX ?= g++
ifeq ($(origin CXX),default)
CXX := g++
endif
CXXSTD   := -std=c++17
WARNINGS := -Wall -Wextra -Wpedantic -Wshadow -Werror
# Firmware-grade code: the rules of DEVELOPERS.md made compiler-enforced.
FW_FLAGS := -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-math-errno
COMMON   := $(CXXSTD) $(WARNINGS) -I. -isystem /usr/include/eigen3 \
            -include firmware/config/eigen_config.hpp -MMD -MP
MUJOCO_LIBS := -lmujoco
# IPOPT (host-only: gaits/optimizer/); headers as system headers keep -Wextra clean.
IPOPT_CFLAGS := -isystem /usr/include/coin -DHAVE_CSTDDEF
IPOPT_LIBS := -lipopt -llapack -ldmumps_seq -lblas -lgfortran -lquadmath -lm -ldl
CPPUTEST_LIBS := -lCppUTestExt -lCppUTest

# Host-only paths: compiled without FW_FLAGS (they may use the C++ library freely).
HOST_ONLY_PATTERNS := host_sim/% tests/% gaits/optimizer/% hal/host/% hal/posix/% hal/replay/% hal/udp/%

# Variants: host (optimised, the programs and the plain test run) and asan (sanitised tests).
# -g1 (line tables only): the template-heavy dynamics/AD code compiles a third faster and its
# objects are ~8x smaller than with -g, and sanitizer reports still name file and line.
# UBSan without its three pointer checks (alignment, null, object-size): instrumenting every
# reference of the Eigen/AD templates with them made the sanitised compile 1.6x slower
# (tests/algorithms/dynamics/test_cassie_dynamics_autodiff.cpp: 180 s against 110 s) and the
# sanitised build most of `make test`'s time, while ASan already stops on a null or out-of-object
# access, and Eigen's own assertions (on in this variant) on a misaligned fixed-size object. Every
# other UBSan check stays (signed overflow, shifts, division by zero, float-to-int overflow,
# bounds, bool/enum values, missing return, unreachable, vptr aside: no RTTI in firmware code).
VARIANT_FLAGS_host := -O2 -g1 -DNDEBUG
VARIANT_FLAGS_asan := -O1 -g1 -fsanitize=address,undefined -fno-sanitize=vptr,alignment,null,object-size \
                      -fno-sanitize-recover=all -fno-omit-frame-pointer
VARIANT_LDFLAGS_asan := -fsanitize=address,undefined

# ---------------------------------------------------------------------------------------------
# Sources
# ---------------------------------------------------------------------------------------------
find_cpp = $(sort $(shell find $(1) -name '*.cpp' 2>/dev/null))

ALG_SRCS  := $(call find_cpp,algorithms)
# GAIT_LIBRARY=full|simple: which model's gait library the firmware's kGaitLibrary is (both tables
# are built; gaits/gait_library_select_$(GAIT_LIBRARY).cpp picks one; README). full, the paper's
# point (its gaits execute as planned); its library is its stepping gait alone today, and the
# controller takes a command beyond it into the foot placement (docs/walking.md).
GAIT_LIBRARY ?= full
ifeq ($(filter full simple,$(GAIT_LIBRARY)),)
$(error GAIT_LIBRARY must be full or simple, not '$(GAIT_LIBRARY)')
endif
GAIT_SRCS := $(sort $(filter-out gaits/gait_library_select_%.cpp,$(wildcard gaits/*.cpp)) \
                    gaits/gait_library_select_$(GAIT_LIBRARY).cpp)
FW_SRCS   := $(filter-out firmware/main.cpp,$(call find_cpp,firmware))
# hal/<dir>/ that are firmware-grade libraries linked into every build (e.g. the UDP codec).
HAL_BACKENDS    := target replay host posix udp
HAL_COMMON_DIRS := $(filter-out $(HAL_BACKENDS),$(notdir $(patsubst %/,%,$(wildcard hal/*/))))
HAL_COMMON_SRCS := $(wildcard hal/*.cpp) $(foreach d,$(HAL_COMMON_DIRS),$(call find_cpp,hal/$(d)))
CORE_SRCS := $(ALG_SRCS) $(GAIT_SRCS) $(FW_SRCS) $(HAL_COMMON_SRCS)

HOST_SIM_APP_SRCS := $(sort $(wildcard host_sim/apps/*.cpp))
HOST_SIM_LIB_SRCS := $(filter-out host_sim/apps/%,$(call find_cpp,host_sim))
HOST_SIM_APPS     := $(patsubst host_sim/apps/%.cpp,$(BUILD)/host/%,$(HOST_SIM_APP_SRCS))

# Gait optimizer (host-only, IPOPT): library + one program per gaits/optimizer/apps/NAME.cpp.
GAIT_OPT_APP_SRCS := $(sort $(wildcard gaits/optimizer/apps/*.cpp))
GAIT_OPT_LIB_SRCS := $(filter-out gaits/optimizer/apps/%,$(call find_cpp,gaits/optimizer))
GAIT_OPT_APPS     := $(patsubst gaits/optimizer/apps/%.cpp,$(BUILD)/host/%,$(GAIT_OPT_APP_SRCS))

TEST_SUPPORT_SRCS := $(call find_cpp,tests/support)
# Closed-loop suites run the firmware on the in-process MuJoCo backend: their own binary.
SIM_TEST_SRCS  := $(call find_cpp,tests/integration tests/hal/host)
# The optimizer's unit tests link IPOPT (host-only): their own binary too.
GAIT_OPT_TEST_SRCS := $(call find_cpp,tests/gaits/optimizer)
UNIT_TEST_SRCS := $(filter-out tests/support/% tests/target/% tests/integration/% tests/hal/host/% tests/gaits/optimizer/%,\
                    $(call find_cpp,tests))

obj = $(patsubst %.cpp,$(BUILD)/$(1)/obj/%.o,$(2))

# A file that holds a list of names and changes only when the list does: depending on it makes a
# library or test binary rebuild when a source file is added or removed (not only when one changes).
list_file = $(BUILD)/lists/$(subst /,_,$(1)).list
define write_list
$(shell mkdir -p $(BUILD)/lists; f='$(call list_file,$(1))'; n='$(sort $(2))'; \
        [ -f "$$f" ] && [ "$$(cat "$$f")" = "$$n" ] || printf '%s' "$$n" > "$$f")
endef
fw_or_host_flags = $(if $(filter $(HOST_ONLY_PATTERNS),$(1)),$(if $(filter gaits/optimizer/% tests/%,$(1)),$(IPOPT_CFLAGS)),$(FW_FLAGS))

# ---------------------------------------------------------------------------------------------
# Host variants (host, asan): objects, libraries, test binaries
# ---------------------------------------------------------------------------------------------
define host_variant
$(BUILD)/$(1)/obj/%.o: %.cpp | deps
	@mkdir -p $$(@D)
	$$(Q)$$(CXX) $$(COMMON) $$(VARIANT_FLAGS_$(1)) $$(call fw_or_host_flags,$$<) -c $$< -o $$@

$(call write_list,$(1)_core,$(CORE_SRCS))
$(call write_list,$(1)_host_sim,$(HOST_SIM_LIB_SRCS))
$(call write_list,$(1)_gait_optimizer,$(GAIT_OPT_LIB_SRCS))
$(call write_list,$(1)_unit_tests,$(UNIT_TEST_SRCS))
$(call write_list,$(1)_sim_tests,$(SIM_TEST_SRCS))
$(call write_list,$(1)_gait_opt_tests,$(GAIT_OPT_TEST_SRCS))
$(BUILD)/$(1)/lib/libcassie_core.a: $(call obj,$(1),$(CORE_SRCS)) $(call list_file,$(1)_core)
$(BUILD)/$(1)/lib/libhost_sim.a: $(call obj,$(1),$(HOST_SIM_LIB_SRCS)) $(call list_file,$(1)_host_sim)
$(BUILD)/$(1)/lib/libgait_optimizer.a: $(call obj,$(1),$(GAIT_OPT_LIB_SRCS)) $(call list_file,$(1)_gait_optimizer)
$(BUILD)/$(1)/lib/libhal_replay.a: $(call obj,$(1),$(call find_cpp,hal/replay))
$(BUILD)/$(1)/lib/libhal_host.a: $(call obj,$(1),$(call find_cpp,hal/host))
$(BUILD)/$(1)/lib/libhal_posix.a: $(call obj,$(1),$(call find_cpp,hal/posix))
$(BUILD)/$(1)/lib/libhal_udp.a: $(call obj,$(1),$(call find_cpp,hal/udp))

$(1)_UNIT_LIBS := $(BUILD)/$(1)/lib/libhost_sim.a $(BUILD)/$(1)/lib/libhal_replay.a \
                  $(BUILD)/$(1)/lib/libcassie_core.a $(BUILD)/$(1)/lib/libhal_udp.a
$(1)_SIM_LIBS  := $(BUILD)/$(1)/lib/libhost_sim.a $(BUILD)/$(1)/lib/libhal_host.a \
                  $(BUILD)/$(1)/lib/libhal_posix.a $(BUILD)/$(1)/lib/libcassie_core.a

$(BUILD)/$(1)/tests/unit_tests: $(call obj,$(1),$(UNIT_TEST_SRCS) $(TEST_SUPPORT_SRCS)) $$($(1)_UNIT_LIBS) $(call list_file,$(1)_unit_tests)
	@mkdir -p $$(@D)
	$$(L)$$(CXX) $$(VARIANT_LDFLAGS_$(1)) -o $$@ $$(filter %.o,$$^) -Wl,--start-group $$($(1)_UNIT_LIBS) -Wl,--end-group $(MUJOCO_LIBS) $(CPPUTEST_LIBS)

$(BUILD)/$(1)/tests/sim_tests: $(call obj,$(1),$(SIM_TEST_SRCS) $(TEST_SUPPORT_SRCS)) $$($(1)_SIM_LIBS) $(call list_file,$(1)_sim_tests)
	@mkdir -p $$(@D)
	$$(L)$$(CXX) $$(VARIANT_LDFLAGS_$(1)) -o $$@ $$(filter %.o,$$^) -Wl,--start-group $$($(1)_SIM_LIBS) -Wl,--end-group $(MUJOCO_LIBS) $(CPPUTEST_LIBS)

$(1)_GAIT_OPT_LIBS := $(BUILD)/$(1)/lib/libgait_optimizer.a $(BUILD)/$(1)/lib/libcassie_core.a
$(BUILD)/$(1)/tests/gait_opt_tests: $(call obj,$(1),$(GAIT_OPT_TEST_SRCS) $(TEST_SUPPORT_SRCS)) $$($(1)_GAIT_OPT_LIBS) $(call list_file,$(1)_gait_opt_tests)
	@mkdir -p $$(@D)
	$$(L)$$(CXX) $$(VARIANT_LDFLAGS_$(1)) -o $$@ $$(filter %.o,$$^) -Wl,--start-group $$($(1)_GAIT_OPT_LIBS) -Wl,--end-group $(IPOPT_LIBS) $(CPPUTEST_LIBS)

$(1)_TEST_BINS := $(BUILD)/$(1)/tests/unit_tests $(if $(SIM_TEST_SRCS),$(BUILD)/$(1)/tests/sim_tests) \
                  $(if $(GAIT_OPT_TEST_SRCS),$(BUILD)/$(1)/tests/gait_opt_tests)
endef
$(eval $(call host_variant,host))
$(eval $(call host_variant,asan))

$(BUILD)/%.a:
	@mkdir -p $(@D)
	@rm -f $@
	@ar rcs $@ $(filter %.o,$^)

# Host programs --------------------------------------------------------------------------------
HOST_LIBS_SIM := $(BUILD)/host/lib/libhost_sim.a $(BUILD)/host/lib/libhal_host.a \
                 $(BUILD)/host/lib/libhal_posix.a $(BUILD)/host/lib/libcassie_core.a
$(HOST_SIM_APPS): $(BUILD)/host/%: $(BUILD)/host/obj/host_sim/apps/%.o $(HOST_LIBS_SIM)
	$(L)$(CXX) -o $@ $< -Wl,--start-group $(HOST_LIBS_SIM) -Wl,--end-group $(MUJOCO_LIBS)

# cassie-run with each gait library whatever GAIT_LIBRARY is (make sim's fidelity runs, docs/walking.md
# "Fidelity"): the selector object linked ahead of the core library, whose own selector is then not
# pulled from the archive.
$(BUILD)/host/cassie-run-full $(BUILD)/host/cassie-run-simple: $(BUILD)/host/cassie-run-%: \
    $(BUILD)/host/obj/host_sim/apps/cassie-run.o $(BUILD)/host/obj/gaits/gait_library_select_%.o $(HOST_LIBS_SIM)
	$(L)$(CXX) -o $@ $(filter %.o,$^) -Wl,--start-group $(HOST_LIBS_SIM) -Wl,--end-group $(MUJOCO_LIBS)

GAIT_OPT_LIBS := $(BUILD)/host/lib/libgait_optimizer.a $(BUILD)/host/lib/libhal_posix.a $(BUILD)/host/lib/libcassie_core.a
$(GAIT_OPT_APPS): $(BUILD)/host/%: $(BUILD)/host/obj/gaits/optimizer/apps/%.o $(GAIT_OPT_LIBS)
	$(L)$(CXX) -o $@ $< -Wl,--start-group $(GAIT_OPT_LIBS) -Wl,--end-group $(IPOPT_LIBS)

# The firmware as a Linux program on the Agility UDP link (hal/udp/ provides main()).
FW_UDP_LIBS := $(BUILD)/host/lib/libhal_udp.a $(BUILD)/host/lib/libhal_posix.a $(BUILD)/host/lib/libcassie_core.a
$(BUILD)/host/cassie-fw-udp: $(BUILD)/host/obj/firmware/main.o $(FW_UDP_LIBS)
	$(L)$(CXX) -o $@ $< -Wl,--start-group $(FW_UDP_LIBS) -Wl,--end-group

HOST_PROGRAMS := $(HOST_SIM_APPS) $(GAIT_OPT_APPS) $(if $(wildcard hal/udp/*.cpp),$(BUILD)/host/cassie-fw-udp)
# Closed-loop suites also start host programs (UDP loopback tests).
$(BUILD)/host/tests/sim_tests $(BUILD)/asan/tests/sim_tests: | $(BUILD)/host/cassie-sim $(BUILD)/host/cassie-fw-udp
.PHONY: host
host: $(HOST_PROGRAMS)

# ---------------------------------------------------------------------------------------------
# Bare-metal Cortex-M7 target
# ---------------------------------------------------------------------------------------------
ARM_CXX  := arm-none-eabi-g++
ARM_SIZE := arm-none-eabi-size
TARGET_CPU := -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb
TARGET_CXXFLAGS := $(CXXSTD) $(WARNINGS) $(TARGET_CPU) $(FW_FLAGS) -O2 -g -DNDEBUG \
                   -DCASSIE_TARGET_BUILD -ffunction-sections -fdata-sections -fno-use-cxa-atexit \
                   -fstack-usage -fcallgraph-info=su -I. -isystem /usr/include/eigen3 \
                   -include firmware/config/eigen_config.hpp -MMD -MP
TARGET_LD_SCRIPT := linker/cortex_m7_mps2_an500.ld
TARGET_LDFLAGS := $(TARGET_CPU) -T $(TARGET_LD_SCRIPT) -nostartfiles --specs=nano.specs \
                  -Wl,--gc-sections -Wl,--no-warn-rwx-segments
TARGET_SRCS := $(CORE_SRCS) $(call find_cpp,hal/target) firmware/main.cpp
TARGET_OBJS := $(call obj,target,$(TARGET_SRCS))
TARGET_ELF  := $(BUILD)/target/cassie-fw.elf

$(BUILD)/target/obj/%.o: %.cpp | deps
	@mkdir -p $(@D)
	$(Q)$(ARM_CXX) $(TARGET_CXXFLAGS) -c $< -o $@

# Links an image and runs the heap-symbol check on it: an image that links malloc never exists.
define link_target_image
	@mkdir -p $(@D)
	$(L)$(ARM_CXX) $(TARGET_LDFLAGS) -Wl,-Map=$@.map -o $@.unchecked $(1) -lm
	@tools/check_no_heap.sh $@.unchecked
	@mv $@.unchecked $@
endef

# The list file relinks the image when its sources change without a newer object (GAIT_LIBRARY).
$(call write_list,target_srcs,$(TARGET_SRCS))
$(TARGET_ELF): $(TARGET_OBJS) $(TARGET_LD_SCRIPT) tools/check_no_heap.sh $(call list_file,target_srcs)
	$(call link_target_image,$(TARGET_OBJS))

# Negative tests of the heap check: each of these images must be rejected by it. They link with
# newlib's nosys stubs (which provide _sbrk) and a heap start symbol: the realistic way an
# allocating image gets built.
HEAP_NEGATIVE_SRCS := $(wildcard tests/target/heap_check_negative/*.cpp)
TARGET_BASE_OBJS := $(filter-out $(call obj,target,firmware/main.cpp),$(TARGET_OBJS))
$(BUILD)/target/heap_check_negative/%.elf: $(BUILD)/target/obj/tests/target/heap_check_negative/%.o \
                                            $(TARGET_BASE_OBJS)
	@mkdir -p $(@D)
	$(L)$(ARM_CXX) $(TARGET_LDFLAGS) --specs=nosys.specs -Wl,--defsym=end=_ebss -o $@ $^ -lm

.PHONY: target target-heap-negative target-run
target: $(TARGET_ELF) target-heap-negative
	@echo "== size: text = code + rodata (flash); data = initialised RAM (also in flash); bss = zeroed RAM incl. the 32 KiB stack"
	@$(ARM_SIZE) $(TARGET_ELF)
	@echo "== stack report (-fstack-usage / -fcallgraph-info)"
	@python3 tools/stack_report.py $(BUILD)/target/obj

target-heap-negative: $(patsubst tests/target/heap_check_negative/%.cpp,$(BUILD)/target/heap_check_negative/%.elf,$(HEAP_NEGATIVE_SRCS))
	@for elf in $^; do \
	  if tools/check_no_heap.sh $$elf > $$elf.log 2>&1; then \
	    echo "heap check FAILED to reject $$elf"; exit 1; \
	  else \
	    echo "heap check rejects $$(basename $$elf): $$(sed -nE "s/.*forbidden symbol '([^']*)'.*/\1/p" $$elf.log | paste -sd, -)"; \
	  fi; \
	done

QEMU := qemu-system-arm
QEMU_FLAGS := -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial none \
              -semihosting-config enable=on,target=native -icount shift=0
target-run: $(TARGET_ELF)
	timeout 120 $(QEMU) $(QEMU_FLAGS) -kernel $(TARGET_ELF)

# ---------------------------------------------------------------------------------------------
# Tests, benchmarks, simulation
# ---------------------------------------------------------------------------------------------
.PHONY: test test-build
test-build: $(host_TEST_BINS) $(asan_TEST_BINS)
test: test-build $(BUILD)/host/gait-opt
	@tools/run_tests.sh $(filter-out %/sim_tests,$(host_TEST_BINS) $(asan_TEST_BINS)) tools/gait_selftest.sh \
	  --alone $(filter %/sim_tests,$(host_TEST_BINS) $(asan_TEST_BINS))

.PHONY: fuzz fuzz-long
fuzz: | deps
	tools/fuzz.sh 60
fuzz-long: | deps
	tools/fuzz.sh --runs 10000000 cassie_out_decoder

.PHONY: bench bench-gaits gaits gait-selftest
bench: host
	@tools/bench.sh

# Table 1 of the paper side by side: both models solved from a cold start (build/bench/gaits.txt).
bench-gaits: $(BUILD)/host/gait-bench
	@mkdir -p $(BUILD)/bench
	$(BUILD)/host/gait-bench --out $(BUILD)/bench/gaits.txt

# Regenerates the baked gaits (gaits/gait_table_*.cpp, gaits/gait_library_{full,simple}_table.cpp) with the
# optimizer and checks them; a normal build uses the checked-in tables and needs no IPOPT.
gaits: $(BUILD)/host/gait-opt $(BUILD)/host/gait-library $(BUILD)/host/gait-check
	tools/make_gaits.sh

# The optimizer's own checks (also run by `make test`): IPOPT's derivative checker on a small
# instance of both models, and two solves of the simple model that must agree bit for bit.
gait-selftest: $(BUILD)/host/gait-opt
	@tools/gait_selftest.sh

.PHONY: sim video figures
# Every scenario in host_sim/scenarios/, closed loop in-process (firmware + MuJoCo), the walking
# scenario first: build/sim/<name>/{log.csv,summary.json,*.png}, build/sim/summary.json (top level:
# the walking scenario, then "scenarios"), and the paper's Figs. 5, 6 of the walking run; then the
# fidelity runs (below: "fidelity" in build/sim/summary.json, Figs. 4, 7, 8 in build/sim/fidelity/).
sim: host $(BUILD)/host/cassie-run-full $(BUILD)/host/cassie-run-simple
	build/host/cassie-run host_sim/scenarios/walking.scn $(filter-out host_sim/scenarios/walking.scn,$(wildcard host_sim/scenarios/*.scn)) --out $(BUILD)/sim
	gnuplot -c tools/plot_walking.gp $(BUILD)/sim/walking
	$(call fidelity_runs,--summary $(BUILD)/sim/summary.json)

# The fidelity runs (docs/walking.md, "Fidelity"): stepping in place with each gait library, the
# plan-versus-execution numbers of both (into summary.json's "fidelity" with $(1)) and Figs. 4, 7, 8.
define fidelity_runs
	$(BUILD)/host/cassie-run-full host_sim/fidelity/stepping_in_place.scn --out $(BUILD)/sim/fidelity/full --parents --no-plots
	$(BUILD)/host/cassie-run-simple host_sim/fidelity/stepping_in_place.scn --out $(BUILD)/sim/fidelity/simple --parents --no-plots
	$(BUILD)/host/cassie-fidelity $(BUILD)/sim/fidelity/full $(BUILD)/sim/fidelity/simple $(1)
	gnuplot -c tools/plot_fidelity.gp $(BUILD)/sim/fidelity
endef

# The paper's figures (PNG, docs/walking.md): Figs. 5, 6 from the walking scenario
# (build/sim/walking/), Figs. 4, 7, 8 from the fidelity runs (build/sim/fidelity/).
figures: host $(BUILD)/host/cassie-run-full $(BUILD)/host/cassie-run-simple
	build/host/cassie-run host_sim/scenarios/walking.scn --out $(BUILD)/sim/walking --parents
	gnuplot -c tools/plot_walking.gp $(BUILD)/sim/walking
	$(call fidelity_runs)

video: host
	rm -rf $(BUILD)/video/frames
	build/host/cassie-run host_sim/scenarios/drop_unpowered.scn --out $(BUILD)/video --frames $(BUILD)/video/frames --fps 30 --no-plots
	tools/make_video.sh $(BUILD)/video/frames $(BUILD)/video/drop_unpowered.mp4 30

# ---------------------------------------------------------------------------------------------
.PHONY: deps clean
deps:
	@tools/install_deps.sh

clean:
	rm -rf $(BUILD)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
