# railfmu: builds the FMUs into build/, installs the Python package, runs and tests.
#   make run    build the FMUs and write the stability report (build/report/report.md)
#   make test   build and pass the tests
#   make bench  performance figures (stepper alone, end to end, baselines, sweep, coupling)
#   make mutate deliberate bugs in a scratch copy, each against the tests that must catch it
BUILD  := build
# The interpreter everything runs with. SYS_PYTHON is the one found on the machine; when it refuses
# `pip install` into itself (PEP 668: an "externally managed" system Python, as on stock Debian,
# outside any virtual environment), a project venv under build/venv is made from it and used
# instead, as it is once it exists. PYTHON=... on the command line chooses the interpreter outright.
SYS_PYTHON ?= python3
VENV   := $(BUILD)/venv
EXTERNALLY_MANAGED := $(shell $(SYS_PYTHON) -c "import os, sys, sysconfig; \
  sys.exit(0 if sys.prefix == sys.base_prefix and os.path.exists(os.path.join(sysconfig.get_path('stdlib'), 'EXTERNALLY-MANAGED')) else 1)" \
  2>/dev/null && echo 1)
ifneq ($(wildcard $(VENV)/bin/python),)
  PYTHON ?= $(VENV)/bin/python
else ifeq ($(EXTERNALLY_MANAGED),1)
  PYTHON ?= $(VENV)/bin/python
else
  PYTHON ?= $(SYS_PYTHON)
endif
# The FMI 2.0 headers come from the installed fmpy package (not vendored); '=' defers the
# look-up until a compile needs it, i.e. after `deps` has installed fmpy.
FMI_HEADERS = $(shell $(PYTHON) -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))")
CC     ?= cc
# the build-time generators that are C programs run on the build machine (differs when cross-compiling)
HOSTCC ?= $(CC)
OPT    ?= -O3
# the floating-point contract (README.md): a * b + c rounded twice, as written, never fused into a
# multiply-add, whatever CC and OPT (e.g. -march=native) would otherwise allow; the tests' exact
# zeros and bit-identical comparisons rely on it. FPCONTRACT= builds with the compiler's default.
FPCONTRACT ?= -ffp-contract=off
CWARN  := -std=c99 -Wall -Wextra -Werror -pedantic
CFLAGS_FMU = $(CWARN) $(OPT) $(FPCONTRACT) -fPIC -fvisibility=hidden
HOSTCFLAGS = $(CWARN) -O1 $(FPCONTRACT)
DEPS_STAMP := $(BUILD)/.deps-installed
# win64 binaries, cross-built with mingw-w64 (README.md, "Platforms and tools checked"). WIN64=auto
# builds them when WIN_CC is installed and says so when it is not; WIN64=1 requires them (CI);
# WIN64=0 leaves them out. Statically linked libgcc: the DLLs need system DLLs only.
WIN_CC ?= x86_64-w64-mingw32-gcc
WIN64  ?= auto
ifeq ($(WIN64),auto)
  override WIN64 := $(if $(shell command -v $(WIN_CC) 2>/dev/null),1,0)
  ifeq ($(WIN64),0)
    $(info note: $(WIN_CC) not found (Debian: gcc-mingw-w64-x86-64, or `make deps-win64`): the FMUs get linux64 binaries only)
  endif
endif
CFLAGS_DLL = $(CWARN) $(OPT) $(FPCONTRACT)
LDFLAGS_DLL := -shared -static-libgcc -s -Wl,--no-insert-timestamp
# the checkout's own package wins over any installed copy
export PYTHONPATH := $(CURDIR)/python$(if $(PYTHONPATH),:$(PYTHONPATH))

# the version-neutral wrapper core and the FMI 2.0 layer (the FMI 3.0 layer: FMI3_SRC below)
CORE_SRC   := fmu_src/common/fmu_core.c
COMMON_SRC := $(CORE_SRC) fmu_src/common/fmi2_cs.c
MODEL_DOC  := docs/model.md
COMMON_HDR := fmu_src/common/fmu_core.h fmu_src/common/fmu_model.h fmu_src/common/fmu_vars.h fmu_src/common/portable_math.h

# ---- the FMUs: identifier, model description, model directory, model sources ----
RailVehicle_MD  := modelDescription.xml
RailVehicle_DIR := fmu_src/vehicle
RailVehicle_SRC := $(RailVehicle_DIR)/model.c $(RailVehicle_DIR)/rv_physics.c $(RailVehicle_DIR)/newmark.c
RailVehicle_HDR := $(RailVehicle_DIR)/config.h $(RailVehicle_DIR)/rv_physics.h $(RailVehicle_DIR)/newmark.h

Bridge_MD  := fmu_src/bridge/modelDescription.xml
Bridge_DIR := fmu_src/bridge
Bridge_SRC := $(Bridge_DIR)/model.c $(Bridge_DIR)/bridge_beam.c
Bridge_HDR := $(Bridge_DIR)/config.h $(Bridge_DIR)/bridge_beam.h

Track_MD  := fmu_src/track/modelDescription.xml
Track_DIR := fmu_src/track
Track_SRC := $(Track_DIR)/model.c $(Track_DIR)/track_irreg.c
Track_HDR := $(Track_DIR)/config.h $(Track_DIR)/track_irreg.h

FMUS := RailVehicle Bridge Track

# generated headers beyond model_vars.h, per FMU ($(1) = output dir): the vehicle's step kernel
RailVehicle_GEN = $(1)/gen/RailVehicle/nm_kernel.h
Bridge_GEN =
Track_GEN =

.PHONY: all deps fmus run test bench clean
all: fmus

deps: $(DEPS_STAMP)
$(DEPS_STAMP): python/pyproject.toml
	@mkdir -p $(BUILD)
ifeq ($(PYTHON),$(VENV)/bin/python)
	@if [ ! -x $(VENV)/bin/python ]; then \
	  echo "$(SYS_PYTHON) is externally managed (PEP 668): installing into a project venv, $(VENV)"; \
	  $(SYS_PYTHON) -m venv $(VENV) || { \
	    if command -v apt-get >/dev/null 2>&1 && [ "$$(id -u)" = 0 ]; then \
	      apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends python3-venv \
	        && rm -rf $(VENV) && $(SYS_PYTHON) -m venv $(VENV); \
	    else echo "error: $(SYS_PYTHON) -m venv failed; install the venv module (Debian: apt-get install python3-venv)"; false; fi; }; \
	fi
endif
	$(PYTHON) -m pip install --quiet --disable-pip-version-check -e "python[test]"
	@touch $@

# the compilers and flags of a build directory ($(1); $(2) extra CFLAGS): rewritten only when they
# change, so that a change of CC, OPT or FPCONTRACT rebuilds what they compile; the tests rebuild
# FMU sources with the same compiler and flags (line 1 CC, line 2 the FMU's flags, line 3 the host's)
define FLAGS_template
$(1)/build-flags: FORCE
	@mkdir -p $$(@D)
	@printf '%s\n' '$$(CC)' '$$(CFLAGS_FMU) $(2)' '$$(HOSTCC) $$(HOSTCFLAGS)' > $$@.tmp
	@if cmp -s $$@.tmp $$@; then rm -f $$@.tmp; else mv $$@.tmp $$@; fi
endef
.PHONY: FORCE
FORCE:

# $(1) identifier, $(2) output dir, $(3) extra CFLAGS
define FMU_template
$(2)/gen/$(1)/model_vars.h: $$($(1)_MD) fmu_src/tools/gen_vr.py | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(PYTHON) fmu_src/tools/gen_vr.py $$($(1)_MD) $$@ $(1)

$(2)/$(1)/$(1).so: $$($(1)_SRC) $$($(1)_HDR) $(COMMON_SRC) $(COMMON_HDR) $(2)/gen/$(1)/model_vars.h $$(call $(1)_GEN,$(2)) \
    $(2)/build-flags
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS_FMU) $(3) -I$(2)/gen/$(1) -I$$($(1)_DIR) -Ifmu_src/common -I$$(FMI_HEADERS) \
	    -shared -o $$@ $(COMMON_SRC) $$($(1)_SRC) -lm

# documentation/index.html of the FMU, from its model description and the model document
$(2)/gen/$(1)/index.html: $$($(1)_MD) $(MODEL_DOC) fmu_src/tools/gen_fmu_doc.py | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(PYTHON) fmu_src/tools/gen_fmu_doc.py $$($(1)_MD) $(MODEL_DOC) $$@ $(1)

# $(4): the win64 DLL to pack as well, or nothing
$(2)/$(1).fmu: $(2)/$(1)/$(1).so $(4) $$($(1)_MD) $(2)/gen/$(1)/index.html fmu_src/tools/pack_fmu.py
	$(PYTHON) fmu_src/tools/pack_fmu.py $$@ $(1) $$($(1)_MD) $(2)/$(1)/$(1).so $(if $(4),--win64=$(4)) \
	    --doc=$(2)/gen/$(1)/index.html \
	    $(COMMON_SRC) $(COMMON_HDR) $$($(1)_SRC) $$($(1)_HDR) $(2)/gen/$(1)/model_vars.h $$(call $(1)_GEN,$(2))
endef
# the win64 DLL of $(1) into $(2) (the generated headers are the same as linux64's: the
# generators run on the build host, HOSTCC)
define DLL_template
$(2)/$(1)/$(1).dll: $$($(1)_SRC) $$($(1)_HDR) $(COMMON_SRC) $(COMMON_HDR) $(2)/gen/$(1)/model_vars.h $$(call $(1)_GEN,$(2)) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(WIN_CC) $$(CFLAGS_DLL) -I$(2)/gen/$(1) -I$$($(1)_DIR) -Ifmu_src/common -I$$(FMI_HEADERS) \
	    $(LDFLAGS_DLL) -o $$@ $(COMMON_SRC) $$($(1)_SRC) -lm
endef
# ---- the FMI 3.0 FMUs (README.md, "FMI 3.0"): the same model sources and core with the FMI 3.0 layer, the
# interface generated from the FMI 2.0 model description (fmu_src/tools/gen_fmi3.py). $(1) identifier, $(2) the
# build dir (its gen/ holds model_vars.h and the kernel), $(3) extra CFLAGS, $(4) the win64 DLL or nothing
FMI3_SRC := $(CORE_SRC) fmu_src/common/fmi3_cs.c
GEN_FMI3 := fmu_src/tools/gen_fmi3.py
define FMU3_template
$(2)/fmi3/gen/$(1)/modelDescription.xml: $$($(1)_MD) $(GEN_FMI3) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(PYTHON) $(GEN_FMI3) md $$($(1)_MD) $$@ $(1)
$(2)/fmi3/gen/$(1)/buildDescription.xml: $$($(1)_MD) $(GEN_FMI3) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(PYTHON) $(GEN_FMI3) build $$($(1)_MD) $$@ $(1)
$(2)/fmi3/gen/$(1)/model_vars3.h: $$($(1)_MD) $(GEN_FMI3) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(PYTHON) $(GEN_FMI3) header $$($(1)_MD) $$@ $(1)

$(2)/fmi3/$(1)/$(1).so: $$($(1)_SRC) $$($(1)_HDR) $(FMI3_SRC) $(COMMON_HDR) $(2)/gen/$(1)/model_vars.h $$(call $(1)_GEN,$(2)) \
    $(2)/fmi3/gen/$(1)/model_vars3.h $(2)/build-flags
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS_FMU) $(3) -I$(2)/fmi3/gen/$(1) -I$(2)/gen/$(1) -I$$($(1)_DIR) -Ifmu_src/common -I$$(FMI_HEADERS) \
	    -shared -o $$@ $(FMI3_SRC) $$($(1)_SRC) -lm

# documentation/index.html of the FMI 3.0 FMU, from its FMI 3.0 model description (its names, arrays)
$(2)/fmi3/gen/$(1)/index.html: $(2)/fmi3/gen/$(1)/modelDescription.xml $(2)/fmi3/gen/$(1)/buildDescription.xml \
    $(MODEL_DOC) fmu_src/tools/gen_fmu_doc.py | $(DEPS_STAMP)
	$(PYTHON) fmu_src/tools/gen_fmu_doc.py $(2)/fmi3/gen/$(1)/modelDescription.xml $(MODEL_DOC) $$@ $(1) \
	    $(2)/fmi3/gen/$(1)/buildDescription.xml

$(2)/fmi3/$(1).fmu: $(2)/fmi3/$(1)/$(1).so $(4) $(2)/fmi3/gen/$(1)/modelDescription.xml $(2)/fmi3/gen/$(1)/buildDescription.xml \
    $(2)/fmi3/gen/$(1)/index.html fmu_src/tools/pack_fmu.py
	$(PYTHON) fmu_src/tools/pack_fmu.py $$@ $(1) $(2)/fmi3/gen/$(1)/modelDescription.xml $(2)/fmi3/$(1)/$(1).so \
	    --fmi3 $(if $(4),--win64=$(4)) --doc=$(2)/fmi3/gen/$(1)/index.html --build-description=$(2)/fmi3/gen/$(1)/buildDescription.xml \
	    $(FMI3_SRC) $(COMMON_HDR) $$($(1)_SRC) $$($(1)_HDR) $(2)/gen/$(1)/model_vars.h $(2)/fmi3/gen/$(1)/model_vars3.h \
	    $$(call $(1)_GEN,$(2))
endef
define DLL3_template
$(2)/fmi3/$(1)/$(1).dll: $$($(1)_SRC) $$($(1)_HDR) $(FMI3_SRC) $(COMMON_HDR) $(2)/gen/$(1)/model_vars.h $$(call $(1)_GEN,$(2)) \
    $(2)/fmi3/gen/$(1)/model_vars3.h | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$(WIN_CC) $$(CFLAGS_DLL) -I$(2)/fmi3/gen/$(1) -I$(2)/gen/$(1) -I$$($(1)_DIR) -Ifmu_src/common -I$$(FMI_HEADERS) \
	    $(LDFLAGS_DLL) -o $$@ $(FMI3_SRC) $$($(1)_SRC) -lm
endef
# the vehicle's step kernel (fmu_src/tools/gen_kernel.c): newmark.c's sparse products unrolled for
# the sparsity pattern of the vehicle's matrices; the tool itself builds newmark.c without it
define KERNEL_template
$(1)/gen/RailVehicle/nm_kernel.h: fmu_src/tools/gen_kernel.c $(RailVehicle_DIR)/rv_physics.c $(RailVehicle_DIR)/newmark.c \
    $(RailVehicle_DIR)/rv_physics.h $(RailVehicle_DIR)/newmark.h $(1)/gen/RailVehicle/model_vars.h $(1)/build-flags
	@mkdir -p $$(@D)
	$$(HOSTCC) $$(HOSTCFLAGS) -DNM_NO_KERNEL -I$(1)/gen/RailVehicle -I$(RailVehicle_DIR) -Ifmu_src/common \
	    -o $$(@D)/gen_kernel $$< $(RailVehicle_DIR)/rv_physics.c $(RailVehicle_DIR)/newmark.c -lm
	$$(@D)/gen_kernel > $$@.tmp && mv $$@.tmp $$@
endef
$(eval $(call FLAGS_template,$(BUILD),))
ifeq ($(WIN64),1)
$(foreach f,$(FMUS),$(eval $(call FMU_template,$(f),$(BUILD),,$(BUILD)/$(f)/$(f).dll)))
$(foreach f,$(FMUS),$(eval $(call DLL_template,$(f),$(BUILD))))
$(foreach f,$(FMUS),$(eval $(call FMU3_template,$(f),$(BUILD),,$(BUILD)/fmi3/$(f)/$(f).dll)))
$(foreach f,$(FMUS),$(eval $(call DLL3_template,$(f),$(BUILD))))
else
$(foreach f,$(FMUS),$(eval $(call FMU_template,$(f),$(BUILD),)))
$(foreach f,$(FMUS),$(eval $(call FMU3_template,$(f),$(BUILD),)))
endif
$(eval $(call KERNEL_template,$(BUILD)))

fmus: $(DEPS_STAMP) $(foreach f,$(FMUS),$(BUILD)/$(f).fmu $(BUILD)/fmi3/$(f).fmu) $(BUILD)/cosim/cosim_loop.so

# the co-simulation master's compiled loop (README.md, "The compiled co-simulation loop"), loaded
# by railfmu.cosim with ctypes from beside the FMUs; $(1) output dir, $(2) extra CFLAGS
COSIM_SRC := fmu_src/cosim/cosim_loop.c
COSIM_HDR := fmu_src/cosim/cosim_loop.h
define COSIM_template
$(1)/cosim/cosim_loop.so: $(COSIM_SRC) $(COSIM_HDR) $(1)/build-flags | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS_FMU) $(2) -Ifmu_src/cosim -I$$(FMI_HEADERS) -shared -o $$@ $(COSIM_SRC) -lm
endef
$(eval $(call COSIM_template,$(BUILD),))

# the main job: the stability report with the paper's settings (160-300 km/h every 10 km/h, 180 s
# each, plus the linear analysis and the continuations in speed; ~1-2 min on 2 cores); the sweep
# part resumes if interrupted
run: fmus
	$(PYTHON) -m railfmu report --out $(BUILD)/report
	@echo "report written: $(abspath $(BUILD))/report/report.md"

test: fmus driver $(if $(filter 1,$(WIN64)),driver-win64)
	$(PYTHON) -m pytest -q tests

# the stepper alone, without FMI or Python: same sources and flags as the FMU (tools/bench.py runs it)
BENCH_SRC := fmu_src/bench/bench_stepper.c fmu_src/bench/nm_dense.c $(RailVehicle_DIR)/rv_physics.c $(RailVehicle_DIR)/newmark.c
BENCH_HDR := fmu_src/bench/nm_dense.h $(RailVehicle_DIR)/rv_physics.h $(RailVehicle_DIR)/newmark.h
# plus, as an in-process baseline, newmark.c built without the generated kernel, its functions renamed
NML_RENAME := $(foreach f,init set_step set_short_step start step valid adapt_init adapt_advance adapt_valid,-Dnm_$(f)=nml_$(f))
$(BUILD)/bench/newmark_loops.o: $(RailVehicle_DIR)/newmark.c $(RailVehicle_DIR)/newmark.h
	@mkdir -p $(@D)
	$(CC) $(CWARN) $(OPT) $(FPCONTRACT) -DNM_NO_KERNEL $(NML_RENAME) -I$(RailVehicle_DIR) -c -o $@ $<
$(BUILD)/bench/bench_stepper: $(BENCH_SRC) $(BENCH_HDR) $(BUILD)/gen/RailVehicle/model_vars.h $(call RailVehicle_GEN,$(BUILD)) \
    $(BUILD)/bench/newmark_loops.o
	@mkdir -p $(@D)
	$(CC) $(CWARN) $(OPT) $(FPCONTRACT) -I$(BUILD)/gen/RailVehicle -I$(RailVehicle_DIR) -Ifmu_src/common -Ifmu_src/bench \
	    -o $@ $(BENCH_SRC) $(BUILD)/bench/newmark_loops.o -lm

bench: fmus $(BUILD)/bench/bench_stepper
	$(PYTHON) tools/bench.py --stepper $(BUILD)/bench/bench_stepper --json $(BUILD)/bench.json

# the mutation check (README.md, "Tests and the mutation check"): each deliberate bug of
# tools/mutants.py in a scratch copy of the tree, built and run against the tests that must
# catch it; MUTANTS="name ..." runs some, MUTATE_JOBS=2 two at a time
MUTATE_JOBS ?= 1
.PHONY: mutate
mutate: fmus driver
	$(PYTHON) tools/mutate.py --jobs $(MUTATE_JOBS) $(MUTANTS)

# ---- FMI conformance tooling (README.md, "FMI conformance"): C test driver, sanitizers, fuzzing, valgrind ----
.PHONY: driver test-sanitize deps-fuzz fuzz deps-valgrind valgrind
DRIVER_SRC  := tests/c/fmi_driver.c
DRIVER_HDR  := tests/c/driver_lib.h
DRIVER_LIBS := -ldl -lpthread -lm
# the normal driver counts allocations (noalloc); the valgrind one must not interpose malloc
$(BUILD)/tests/fmi_driver: $(DRIVER_SRC) $(DRIVER_HDR) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CWARN) $(OPT) $(FPCONTRACT) -DDRIVER_COUNT_ALLOC -I$(FMI_HEADERS) -o $@ $< $(DRIVER_LIBS)
$(BUILD)/tests/fmi_driver_vg: $(DRIVER_SRC) $(DRIVER_HDR) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CWARN) -O1 -g $(FPCONTRACT) -I$(FMI_HEADERS) -o $@ $< $(DRIVER_LIBS)
# the FMI 3.0 driver (trace and resume only), for the cross-platform check of the FMI 3.0 DLLs
DRIVER3_SRC := tests/c/fmi3_driver.c
$(BUILD)/tests/fmi3_driver: $(DRIVER3_SRC) $(DRIVER_HDR) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CWARN) $(OPT) $(FPCONTRACT) -I$(FMI_HEADERS) -o $@ $< -ldl -lm
driver: $(BUILD)/tests/fmi_driver $(BUILD)/tests/fmi3_driver

# the same driver for Windows (LoadLibrary, Windows threads), run under wine by
# tests/test_platforms.py in one wine prefix per build directory, created once (the slow part)
.PHONY: deps-win64 driver-win64
WINE ?= wine
WINEPREFIX_DIR := $(abspath $(BUILD))/wine
export WINEDEBUG := -all
deps-win64:
	@command -v $(WIN_CC) >/dev/null 2>&1 && command -v $(WINE) >/dev/null 2>&1 || { apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends gcc-mingw-w64-x86-64 wine64 wine; }
$(BUILD)/tests/fmi_driver.exe: $(DRIVER_SRC) $(DRIVER_HDR) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(WIN_CC) $(CWARN) $(OPT) $(FPCONTRACT) -I$(FMI_HEADERS) -static-libgcc -o $@ $<
$(BUILD)/tests/fmi3_driver.exe: $(DRIVER3_SRC) $(DRIVER_HDR) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(WIN_CC) $(CWARN) $(OPT) $(FPCONTRACT) -I$(FMI_HEADERS) -static-libgcc -o $@ $<
$(WINEPREFIX_DIR)/.ready:
	@command -v $(WINE) >/dev/null 2>&1 || { echo "$(WINE) not found (Debian: wine64 wine, or \`make deps-win64\`)"; exit 1; }
	@mkdir -p $(@D)
	WINEPREFIX=$(WINEPREFIX_DIR) WINEARCH=win64 wineboot -i >/dev/null 2>&1 || true
	WINEPREFIX=$(WINEPREFIX_DIR) $(WINE) cmd /c exit >/dev/null 2>&1
	@touch $@
driver-win64: $(BUILD)/tests/fmi_driver.exe $(BUILD)/tests/fmi3_driver.exe $(if $(shell command -v $(WINE) 2>/dev/null),$(WINEPREFIX_DIR)/.ready)

# every FMU and the driver with AddressSanitizer + UndefinedBehaviorSanitizer into build/san/;
# the conformance tests run against it (python itself is not leak-checked; the C driver is)
SAN        := $(BUILD)/san
SAN_CFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
$(eval $(call FLAGS_template,$(SAN),$$(SAN_CFLAGS)))
$(foreach f,$(FMUS),$(eval $(call FMU_template,$(f),$(SAN),$$(SAN_CFLAGS))))
$(eval $(call KERNEL_template,$(SAN)))
$(foreach f,$(FMUS),$(eval $(call FMU3_template,$(f),$(SAN),$$(SAN_CFLAGS))))
$(SAN)/tests/fmi_driver: $(DRIVER_SRC) $(DRIVER_HDR) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CWARN) $(SAN_CFLAGS) $(FPCONTRACT) -I$(FMI_HEADERS) -o $@ $< $(DRIVER_LIBS)
$(eval $(call COSIM_template,$(SAN),$$(SAN_CFLAGS)))
test-sanitize: $(DEPS_STAMP) $(foreach f,$(FMUS),$(SAN)/$(f).fmu $(SAN)/fmi3/$(f).fmu) $(SAN)/tests/fmi_driver $(SAN)/cosim/cosim_loop.so
	RAILFMU_FMU_DIR=$(SAN) RAILFMU_SANITIZE=1 LD_PRELOAD="$$($(CC) -print-file-name=libasan.so)" \
	ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	    $(PYTHON) -m pytest -q -p no:cacheprovider tests/test_fmi_conformance.py tests/test_fmi3.py tests/test_compiled_loop.py

# libFuzzer: one target per FMU, linked with its sources; FUZZ_TIME seconds in all (split evenly)
FUZZ_TIME   ?= 60
FUZZ_CC     ?= clang
FUZZ_CFLAGS := -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
FUZZ_STAMP  := $(BUILD)/.deps-fuzz
deps-fuzz: $(FUZZ_STAMP)
$(FUZZ_STAMP):
	@mkdir -p $(@D)
	@if ! printf 'int LLVMFuzzerTestOneInput(const char *d, long n);\nint LLVMFuzzerTestOneInput(const char *d, long n) { (void)d; (void)n; return 0; }\n' \
	    | $(FUZZ_CC) -fsanitize=fuzzer,address -x c - -o $(BUILD)/.fuzz-probe >/dev/null 2>&1; then \
	  echo "installing clang and its libFuzzer runtime (apt-get)"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang && \
	  v=$$(clang -dumpversion | cut -d. -f1) && \
	  { DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends libclang-rt-$$v-dev || true; }; \
	fi
	@rm -f $(BUILD)/.fuzz-probe
	@touch $@
define FUZZ_template
$(BUILD)/fuzz/$(1)/fuzz_fmi: tests/c/fuzz_fmi.c tests/c/fuzz_bytes.h $$($(1)_SRC) $$($(1)_HDR) $(COMMON_SRC) $(COMMON_HDR) $(BUILD)/gen/$(1)/model_vars.h \
    $$(call $(1)_GEN,$(BUILD)) | $(FUZZ_STAMP)
	@mkdir -p $$(@D)
	$$(FUZZ_CC) $$(CWARN) $$(FUZZ_CFLAGS) $$(FPCONTRACT) -I$(BUILD)/gen/$(1) -I$$($(1)_DIR) -Ifmu_src/common -I$$(FMI_HEADERS) \
	    -o $$@ tests/c/fuzz_fmi.c $(COMMON_SRC) $$($(1)_SRC) -lm
endef
$(foreach f,$(FMUS),$(eval $(call FUZZ_template,$(f))))
# the FMI 3.0 layer: tests/c/fuzz_fmi3.c, one target per FMU (FUZZ3_CC, FUZZ3_CFLAGS: the fixed
# programs of its main() with gcc, for valgrind)
define FUZZ3_template
$(BUILD)/fuzz/fmi3-$(1)/fuzz_fmi: tests/c/fuzz_fmi3.c tests/c/fuzz_bytes.h $$($(1)_SRC) $$($(1)_HDR) $(FMI3_SRC) $(COMMON_HDR) $(BUILD)/gen/$(1)/model_vars.h \
    $(BUILD)/fmi3/gen/$(1)/model_vars3.h $$(call $(1)_GEN,$(BUILD)) | $(FUZZ_STAMP)
	@mkdir -p $$(@D)
	$$(FUZZ_CC) $$(CWARN) $$(FUZZ_CFLAGS) $$(FPCONTRACT) -I$(BUILD)/fmi3/gen/$(1) -I$(BUILD)/gen/$(1) -I$$($(1)_DIR) -Ifmu_src/common \
	    -I$$(FMI_HEADERS) -o $$@ tests/c/fuzz_fmi3.c $(FMI3_SRC) $$($(1)_SRC) -lm
$(BUILD)/tests/fmi3-$(1)-check: tests/c/fuzz_fmi3.c tests/c/fuzz_bytes.h $$($(1)_SRC) $$($(1)_HDR) $(FMI3_SRC) $(COMMON_HDR) $(BUILD)/gen/$(1)/model_vars.h \
    $(BUILD)/fmi3/gen/$(1)/model_vars3.h $$(call $(1)_GEN,$(BUILD)) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	$$(CC) $$(CWARN) -O1 -g $$(FPCONTRACT) -DFUZZ3_MAIN -I$(BUILD)/fmi3/gen/$(1) -I$(BUILD)/gen/$(1) -I$$($(1)_DIR) \
	    -Ifmu_src/common -I$$(FMI_HEADERS) -o $$@ tests/c/fuzz_fmi3.c $(FMI3_SRC) $$($(1)_SRC) -lm
endef
$(foreach f,$(FMUS),$(eval $(call FUZZ3_template,$(f))))
FUZZ_TARGETS := $(FMUS) $(addprefix fmi3-,$(FMUS))
fuzz: $(foreach f,$(FMUS),$(BUILD)/fuzz/$(f)/fuzz_fmi $(BUILD)/fuzz/fmi3-$(f)/fuzz_fmi)
	@each=$$(( $(FUZZ_TIME) / $(words $(FUZZ_TARGETS)) )); [ $$each -ge 1 ] || each=1; \
	for f in $(FUZZ_TARGETS); do \
	  d=$(BUILD)/fuzz/$$f; mkdir -p $$d/corpus; \
	  echo "fuzz: $$f for $$each s"; \
	  $$d/fuzz_fmi -max_total_time=$$each -timeout=20 -rss_limit_mb=2048 -max_len=4096 \
	      -artifact_prefix=$$d/ -print_final_stats=1 $$d/corpus 2>$$d/fuzz.log \
	    || { tail -60 $$d/fuzz.log; echo "fuzz: $$f FAILED (reproduce: $$d/fuzz_fmi $$d/crash-*)"; exit 1; }; \
	  grep -E "^Done|stat::number_of_executed_units|cov:" $$d/fuzz.log | tail -2; \
	done

# memcheck over one full simulation (the DefaultExperiment), plus the state and callback checks
VALGRIND_OPTS := --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect,possible \
                 --errors-for-leak-kinds=definite,indirect,possible --track-origins=yes
deps-valgrind:
	@command -v valgrind >/dev/null 2>&1 || { apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends valgrind; }
valgrind: deps-valgrind fmus $(BUILD)/tests/fmi_driver_vg $(foreach f,$(FMUS),$(BUILD)/tests/fmi3-$(f)-check)
	@for f in $(FMUS); do \
	  echo "valgrind: $$f FMI 3.0 (tests/c/fuzz_fmi3.c, fixed programs)"; \
	  valgrind $(VALGRIND_OPTS) --log-file=$(BUILD)/tests/$$f.fmi3.valgrind $(BUILD)/tests/fmi3-$$f-check \
	    || { cat $(BUILD)/tests/$$f.fmi3.valgrind; exit 1; }; \
	  grep -E "ERROR SUMMARY|in use at exit|definitely lost" $(BUILD)/tests/$$f.fmi3.valgrind | sed 's/^==[0-9]*== /  /'; \
	done
	@for f in $(FMUS); do \
	  $(PYTHON) tests/c/fmu_plan.py $(BUILD)/$$f.fmu $(BUILD)/tests/$$f.plan || exit 1; \
	  for cmd in run state callbacks; do \
	    echo "valgrind: $$f $$cmd"; \
	    valgrind $(VALGRIND_OPTS) --log-file=$(BUILD)/tests/$$f.$$cmd.valgrind \
	      $(BUILD)/tests/fmi_driver_vg $$cmd $(BUILD)/$$f/$$f.so $(BUILD)/tests/$$f.plan \
	      || { cat $(BUILD)/tests/$$f.$$cmd.valgrind; exit 1; }; \
	    grep -E "ERROR SUMMARY|in use at exit|definitely lost" $(BUILD)/tests/$$f.$$cmd.valgrind | sed 's/^==[0-9]*== /  /'; \
	  done; \
	done

clean:
	rm -rf $(BUILD)
