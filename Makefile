# Fountain-flow migration: the pipeline.  This file is its table of contents.
#
#   make            build the solver (build/ffsim, build/ffsweep, build/ffxdmf)
#   make check      install missing Debian packages (as root), build, run the
#                   unit and physics tests and the paper's claims
#   make figures    every figure panel: HDF5 under build/, PDF+PNG under
#                   build/figures/ (parallel: make -j2 figures)
#   make movies     the paper's movies: HDF5 under build/, frames (PPM), VTK
#                   series (.vtu + .pvd), mp4 and PNG still under
#                   build/movies/NAME/ (parallel: make -j2 movies)
#   make stability  the stiff and extreme cases: build/stability.md
#   make robustness the steady driver on the hard points (sweeps)
#   make deps       only the package check / install
#
# Everything generated goes under build/.

BUILD   := build
.DEFAULT_GOAL := all
CC      ?= gcc
CFLAGS  ?= -O2 -g
CFLAGS  += -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -pedantic \
           -Isolver -I/usr/include/suitesparse -I/usr/include/hdf5/serial
GIT_COMMIT := $(shell git describe --always --dirty --long 2>/dev/null || echo unknown)
LDLIBS  := -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lgmsh -lcholmod -lumfpack \
           -lhdf5 -lhdf5_hl -lgsl -lgslcblas -linih -lm

# Debian packages the build and the tests need.
DEB_PKGS := gcc make pkg-config libgsl-dev libsuitesparse-dev libhdf5-dev \
            hdf5-tools libgmsh-dev libinih-dev libcmocka-dev libplplot-dev \
            plplot-driver-cairo libxml2-dev ffmpeg python3-h5py \
            python3-paraview xvfb xauth

LIB_SRC := $(filter-out solver/ff_run.c solver/ffsweep.c solver/ffxdmf.c,$(wildcard solver/*.c))
LIB_OBJ := $(patsubst solver/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))
TEST_SRC := $(wildcard tests/t*.c)
TEST_BIN := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))

.PHONY: all deps check unit claims claims-fig2a claims-fig2b claims-fig2c \
        claims-fig3a claims-fig3b claims-eos clean stability figures \
        convergence bench movies movie-stills robustness

# ---- figure panels -------------------------------------------------------
# A panel file params/NAME.ini lists its curves as [curve ID] sections; each
# curve is one continuation run (ffsweep), curves run in parallel under
# make -j, and the panel HDF5 gathers them, one group per curve.
curves = $(shell sed -n 's/^\[curve \(.*\)\]/\1/p' params/$(1).ini)

# panel(NAME): params/NAME.ini -> build/NAME/CURVE.h5 (one ffsweep each) ->
# build/NAME.h5
define panel
$(BUILD)/$(1)/%.h5: params/$(1).ini $(BUILD)/ffsweep
	@mkdir -p $$(@D)
	$(BUILD)/ffsweep $$< --curve $$* -o $$@

$(BUILD)/$(1).h5: $$(foreach c,$$(call curves,$(1)),$(BUILD)/$(1)/$$(c).h5) $(BUILD)/ffxdmf
	sh figures/merge.sh $$@ $$(filter %.h5,$$^)
	$(BUILD)/ffxdmf $$@
endef

$(eval $(call panel,fig2a))      # Fig. 2(a): uniform friction
$(eval $(call panel,fig2b))      # Fig. 2(b): stick-slip friction
$(eval $(call panel,fig2c))      # Fig. 2(c): patterned friction
$(eval $(call panel,fig2c_ncc))  # Fig. 2(c) at the neural-crest estimate
$(eval $(call panel,fig2c_band)) # Fig. 2(c): band and transition widths
$(eval $(call panel,fig3a))      # Fig. 3(a): traction blend
$(eval $(call panel,fig3b))      # Fig. 3(b): self-propulsion
$(eval $(call panel,eos))        # appendix: equation of state
$(eval $(call panel,ci_fig2a))   # cheap versions for make check
$(eval $(call panel,ci_fig2b))
$(eval $(call panel,ci_fig2c))
$(eval $(call panel,ci_fig2c_ncc))
$(eval $(call panel,ci_fig3a))
$(eval $(call panel,ci_fig3b))
$(eval $(call panel,ci_eos))
$(eval $(call panel,robust_stickslip)) # issue 10: the steady driver's
$(eval $(call panel,robust_propelled)) # hard points, counted by
$(eval $(call panel,robust_uniform))   # make robustness

# figure(NAME): build/NAME.h5 -> build/figures/NAME.pdf + .png
define figure
$(BUILD)/figures/$(1).pdf: $(BUILD)/$(1).h5 $(BUILD)/ffplot
	@mkdir -p $$(@D)
	$(BUILD)/ffplot $(1) $$< $(BUILD)/figures/$(1)
endef
FIGURES := fig2a fig2b fig2c fig2c_band fig3a fig3b eos
$(foreach f,$(FIGURES),$(eval $(call figure,$(f))))

figures: deps $(foreach f,$(FIGURES),$(BUILD)/figures/$(f).pdf) $(BUILD)/fig2c_ncc.h5

$(BUILD)/ffplot: figures/ffplot.c figures/plot.c figures/plot.h figures/panel.c figures/panel.h | $(BUILD)/obj
	$(CC) $(CFLAGS) -Ifigures -I/usr/include/plplot figures/ffplot.c figures/plot.c figures/panel.c \
	    $(LDLIBS) -lplplot -o $@
# ---- movies --------------------------------------------------------------
# MOVIES: what `make movies` makes (movie6 uses the self-propelled friction).
MOVIES := movie1 movie2 movie3 movie4 movie5 movie6

# Movie 1 is a transient run writing frames; movies 2-6 are sweep panels
# (one curve, snapshots = all, no error estimate).
$(BUILD)/movie1.h5: params/movie1.ini $(BUILD)/ffsim
	$(BUILD)/ffsim $< -o $@
$(foreach m,movie2 movie3 movie4 movie5 movie6,$(eval $(call panel,$(m))))

# movie(NAME): build/NAME.h5 -> build/movies/NAME/: frame_KKKK.ppm and .vtu,
# NAME.pvd, NAME.png, NAME.mp4 (movies/frames.mk, one rule per frame, so the
# frames render in parallel under make -j)
define movie
.PHONY: $(1)
$(1): $(BUILD)/$(1).h5 $(BUILD)/ffmovie
	@info=$$$$($(BUILD)/ffmovie count $(1) $(BUILD)/$(1).h5) || exit 1; \
	 set -- $$$$info; echo "$(1): $$$$1 frames"; \
	 $$(MAKE) --no-print-directory -f movies/frames.mk MOVIE=$(1) \
	     IN=$(BUILD)/$(1).h5 OUT=$(BUILD)/movies/$(1) N=$$$$1 FPS=$$$$2 \
	     FFMOVIE=$(BUILD)/ffmovie
endef
$(foreach m,movie1 movie2 movie3 movie4 movie5 movie6,$(eval $(call movie,$(m))))

movies: deps
	@$(MAKE) --no-print-directory $(MOVIES)

# the stills shown in README.md are kept in the repository
movie-stills:
	@mkdir -p movies/stills
	@for m in $(MOVIES); do cp $(BUILD)/movies/$$m/$$m.png movies/stills/; done

MOVIE_SRC := figures/ffmovie.c figures/movie.c figures/panel.c figures/plot.c \
             figures/ppm.c figures/sample.c figures/vtk.c
$(BUILD)/ffmovie: $(MOVIE_SRC) $(wildcard figures/*.h) | $(BUILD)/obj
	$(CC) $(CFLAGS) -Ifigures -I/usr/include/plplot $(MOVIE_SRC) $(LDLIBS) -lplplot -o $@

all: $(BUILD)/ffsim $(BUILD)/ffsweep $(BUILD)/ffxdmf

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

$(BUILD)/ffxdmf: $(BUILD)/obj/ffxdmf.o $(BUILD)/libff.a
	$(CC) $(CFLAGS) $^ $(LDLIBS) -o $@

$(BUILD)/tests/%: tests/%.c tests/tutil.h $(BUILD)/libff.a | $(BUILD)/tests
	$(CC) $(CFLAGS) $< $(BUILD)/libff.a $(LDLIBS) -lcmocka -o $@

# the movie and XDMF tests parse the VTK and XDMF files with libxml2 and
# run the programs
$(BUILD)/tests/t30_movie $(BUILD)/tests/t32_xdmf: CFLAGS += -I/usr/include/libxml2
$(BUILD)/tests/t30_movie $(BUILD)/tests/t32_xdmf: LDLIBS += -lxml2

$(BUILD)/obj $(BUILD)/tests:
	mkdir -p $@

# Unit and physics tests (cmocka), then the command-line checks.
check: deps
	@$(MAKE) --no-print-directory unit
	@$(MAKE) --no-print-directory -j2 claims

# Stability on stiff and extreme cases: one rule per row of
# params/stability.tsv (each an ffsim run), gathered into build/stability.md.
STAB_ROWS := $(shell sed -n '/^[^\#]/s/\t.*//p' params/stability.tsv)
$(BUILD)/stability/%.row: params/stability.tsv params/stability.ini $(BUILD)/ffsim
	@mkdir -p $(@D)
	@sh figures/stability_row.sh $(BUILD)/ffsim params/stability.tsv $* $(@D) > $@.tmp && mv $@.tmp $@
	@echo "stability: $* done"
$(BUILD)/stability.md: $(foreach r,$(STAB_ROWS),$(BUILD)/stability/$(r).row)
	sh figures/stability_table.sh $^ > $@.tmp && mv $@.tmp $@
stability: deps $(BUILD)/stability.md
	@cat $(BUILD)/stability.md

# Robustness of the steady driver: the hard points of issue 10 as sweeps
# (fine + coarse mesh, continuation); prints the converged count per curve.
ROBUST := robust_uniform robust_stickslip robust_propelled
robustness: deps $(foreach r,$(ROBUST),$(BUILD)/$(r).h5) $(BUILD)/ffplot
	@for r in $(ROBUST); do echo "== $$r"; $(BUILD)/ffplot stats $(BUILD)/$$r.h5; done

# Work-precision diagram, and the benchmark (see README).
$(BUILD)/ffconv: figures/ffconv.c figures/plot.c figures/plot.h $(BUILD)/libff.a
	$(CC) $(CFLAGS) -Ifigures -I/usr/include/plplot figures/ffconv.c figures/plot.c \
	    $(BUILD)/libff.a $(LDLIBS) -lplplot -o $@

convergence: deps $(BUILD)/ffconv
	@mkdir -p $(BUILD)/figures
	$(BUILD)/ffconv convergence params/convergence.ini $(BUILD)/figures/convergence

bench: deps $(BUILD)/ffconv $(BUILD)/ffsweep $(BUILD)/ffplot
	$(BUILD)/ffconv bench params/convergence.ini
	@sh figures/bench.sh $(MAKE) $(BUILD) $(FIGURES) fig2c_ncc

# The paper's claims, tested on the cheap panels.
claims: claims-fig2a claims-fig2b claims-fig2c claims-fig3a claims-fig3b claims-eos
claims-fig2a: $(BUILD)/claims_fig2a $(BUILD)/ci_fig2a.h5
	$(BUILD)/claims_fig2a paper/claims_fig2a.tsv $(BUILD)/ci_fig2a.h5
claims-fig2b: $(BUILD)/claims_fig2b $(BUILD)/ci_fig2b.h5
	$(BUILD)/claims_fig2b paper/claims_fig2b.tsv $(BUILD)/ci_fig2b.h5
claims-fig2c: $(BUILD)/claims_fig2c $(BUILD)/ci_fig2c.h5 $(BUILD)/ci_fig2c_ncc.h5
	$(BUILD)/claims_fig2c paper/claims_fig2c.tsv $(BUILD)/ci_fig2c.h5 $(BUILD)/ci_fig2c_ncc.h5
claims-fig3a claims-fig3b claims-eos: claims-%: $(BUILD)/claims_% $(BUILD)/ci_%.h5
	$(BUILD)/claims_$* paper/claims_$*.tsv $(BUILD)/ci_$*.h5

$(BUILD)/claims_%: tests/claims_%.c tests/claims.c tests/claims.h figures/panel.c figures/panel.h
	$(CC) $(CFLAGS) -Ifigures -Itests $< tests/claims.c figures/panel.c $(LDLIBS) -o $@

unit: $(BUILD)/ffsim $(BUILD)/ffsweep $(BUILD)/ffxdmf $(BUILD)/ffmovie $(TEST_BIN)
	@set -e; for t in $(TEST_BIN); do echo "== $$t"; $$t; done
	@sh tests/cli.sh $(BUILD)/ffsim
	@sh tests/viewers.sh $(BUILD)

clean:
	rm -rf $(BUILD)
