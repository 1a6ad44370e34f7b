# Fountain-flow migration: the pipeline.  This file is its table of contents.
#
#   make            build the solver (build/ffsim) and its library
#   make check      install missing Debian packages (as root), build, run tests
#   make deps       only the package check / install
#
# Everything generated goes under build/.

BUILD   := build
CC      ?= gcc
CFLAGS  ?= -O2 -g
CFLAGS  += -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -pedantic \
           -Isolver -I/usr/include/suitesparse -I/usr/include/hdf5/serial
GIT_COMMIT := $(shell git describe --always --dirty --long 2>/dev/null || echo unknown)
LDLIBS  := -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lgmsh -lcholmod -lumfpack \
           -lhdf5 -lhdf5_hl -lgsl -lgslcblas -linih -lm

# Debian packages the build and the tests need.
DEB_PKGS := gcc make pkg-config libgsl-dev libsuitesparse-dev libhdf5-dev \
            hdf5-tools libgmsh-dev libinih-dev libcmocka-dev libcairo2-dev

LIB_SRC := $(filter-out solver/ff_run.c solver/ffsweep.c,$(wildcard solver/*.c))
LIB_OBJ := $(patsubst solver/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))
TEST_SRC := $(wildcard tests/t*.c)
TEST_BIN := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))

.PHONY: all deps check unit clean
all: $(BUILD)/ffsim $(BUILD)/ffsweep

deps:
	@sh tests/deps.sh $(DEB_PKGS)

$(BUILD)/obj/%.o: solver/%.c $(wildcard solver/*.h) | $(BUILD)/obj
	$(CC) $(CFLAGS) -c $< -o $@

$(BUILD)/obj/ff_h5.o: CFLAGS += -DFF_GIT_COMMIT='"$(GIT_COMMIT)"'

$(BUILD)/libff.a: $(LIB_OBJ)
	ar rcs $@ $^

$(BUILD)/ffsim: $(BUILD)/obj/ff_run.o $(BUILD)/libff.a
	$(CC) $(CFLAGS) $^ $(LDLIBS) -o $@

$(BUILD)/ffsweep: $(BUILD)/obj/ffsweep.o $(BUILD)/libff.a
	$(CC) $(CFLAGS) $^ $(LDLIBS) -o $@

$(BUILD)/tests/%: tests/%.c tests/tutil.h $(BUILD)/libff.a | $(BUILD)/tests
	$(CC) $(CFLAGS) $< $(BUILD)/libff.a $(LDLIBS) -lcmocka -o $@

$(BUILD)/obj $(BUILD)/tests:
	mkdir -p $@

# Unit and physics tests (cmocka), then the command-line checks.
check: deps
	@$(MAKE) --no-print-directory unit

unit: $(BUILD)/ffsim $(TEST_BIN)
	@set -e; for t in $(TEST_BIN); do echo "== $$t"; $$t; done
	@sh tests/cli.sh $(BUILD)/ffsim

clean:
	rm -rf $(BUILD)
