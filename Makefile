# Fountain-flow migration: the pipeline.  This file is its table of contents.
#
#   make            build the solver (build/ffsim, build/ffsweep, build/ffxdmf)
#   make check      install missing Debian packages (as root), build, run the
#                   unit and physics tests, the paper's claims and the SLURM
#                   back end's test (make slurm-check)
#   make figures    every figure panel: HDF5 under build/, PDF+PNG under
#                   build/figures/ (parallel: make -j2 figures)
#   make movies     the paper's movies: HDF5 under build/, frames (PPM), VTK
#                   series (.vtu + .pvd), mp4 and PNG still under
#                   build/movies/NAME/ (parallel: make -j2 movies)
#   make stability  the stiff and extreme cases: build/stability.md
#   make orders     observed order of V and E on three meshes at the ends,
#                   optimum and stiffest points of every CI panel:
#                   build/orders.md (make orders-full: the figure panels,
#                   build/orders_full.md; ORDERS_IN=DIR reads the panels there)
#   make orders-rule  params/ orders and floors against paper/orders_*.tsv
#   make bounds     the CI panels' estimates against a mesh finer by 2 (in check)
#   make robustness the steady driver on the hard points (sweeps)
#   make robustness-cold  the same points, each from the rest state
#   make sanitize   the unit suite and short runs under ASan + UBSan (slow)
#   make fuzz       the scene-file fuzz test alone (also in make check)
#   make figure-layout  the figures' text-overlap check alone (in make check)
#   make clean-tmp  remove temporaries left by killed runs (*.tmp.PID)
#   make map        the example study beyond the paper: E over zeta x alpha,
#                   uniform friction (build/figures/map_uniform.{pdf,png})
#   make slurm-check  the SLURM back end against a single-node SLURM cluster
#                   started on this machine (tests/slurm.sh; root; in check)
#   make ... SLURM=1  every solver run an srun task (README "Running on a
#                   SLURM cluster"; sbatch -n N figures/make.sbatch TARGET...)
#   make deps       only the package check / install (make deps-slurm: the
#                   SLURM test's, slurm-wlm and munge)
#   make paper      the reproduction report build/paper/reproduction.pdf (and
#                   its pages as PNG) from the panels built (full ones where
#                   present, else CI; PANELS=ci: CI only); after make figures
#   make paper-deps only the report's packages (LaTeX)
#
# The body below follows this list: toolchain and packages, the library
# (solver/), the programs (solver/programs/), the renderers (figures/), the
# tests and make check, then the pipelines: where the solver runs (SLURM),
# figure panels and figures, studies beyond the paper (map, robustness,
# readings, convergence, bench), movies, row studies (stability, tail,
# order), observed orders, the report; last housekeeping.  One rule (or
# one macro call) per panel and per movie.
#
# Everything generated goes under build/.

# ==== toolchain =============================================================
BUILD   := build
.DEFAULT_GOAL := all
CC      ?= gcc
# CFLAGS is the user's (make CFLAGS='-O0 -g'); the language,
# warnings and include paths the build needs are in FF_CFLAGS, always used.
CFLAGS  ?= -O2 -g
FF_CFLAGS := -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -pedantic \
           -Isolver -I/usr/include/suitesparse -I/usr/include/hdf5/serial
ALL_CFLAGS = $(FF_CFLAGS) $(CFLAGS)
GIT_COMMIT := $(shell git describe --always --dirty --long 2>/dev/null || echo unknown)
LDLIBS  := -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lgmsh -lcholmod -lumfpack \
           -lhdf5 -lhdf5_hl -lgsl -lgslcblas -linih -larpack -lm

.PHONY: order-study all deps check unit test test-unit test-physics test-programs test-claims claims claims-fig2a claims-fig2b claims-fig2c \
        claims-fig3a claims-fig3b claims-eos clean stability orders orders-full orders-rule bounds figures map slurm-check deps-slurm \
        convergence bench movies movie-stills robustness robustness-cold readings tail-study \
        sanitize sanitize-quick san-programs san-tests fuzz clean-tmp figure-layout paper paper-deps

# ==== Debian packages =======================================================
# Debian packages the build and the tests need.
DEB_PKGS := gcc make pkg-config libgsl-dev libsuitesparse-dev libhdf5-dev \
            hdf5-tools libgmsh-dev libinih-dev libcmocka-dev libplplot-dev \
            plplot-driver-cairo libxml2-dev ffmpeg python3-h5py \
            python3-paraview xvfb xauth libarpack2-dev
# and those of the SLURM test only (make slurm-check, make check), kept
# apart so that make figures never needs a SLURM installation
DEB_PKGS_SLURM := slurm-wlm munge

# Debian packages `make paper` needs beyond those (LaTeX, pdftoppm); not
# needed by make check.
PAPER_PKGS := texlive-latex-base texlive-latex-recommended texlive-fonts-recommended \
              lmodern poppler-utils python3-h5py
deps:
	@sh tests/deps.sh $(DEB_PKGS)
deps-slurm: deps
	@sh tests/deps.sh $(DEB_PKGS_SLURM)
paper-deps:
	@sh tests/deps.sh $(PAPER_PKGS)

# ==== the library: every solver/*.c ========================================
LIB_SRC := $(wildcard solver/*.c)
LIB_OBJ := $(patsubst solver/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))

$(BUILD)/obj/%.o: solver/%.c $(wildcard solver/*.h) | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/obj/ff_h5.o: FF_CFLAGS += -DFF_GIT_COMMIT='"$(GIT_COMMIT)"'

$(BUILD)/libff.a: $(LIB_OBJ)
	ar rcs $@ $^

$(BUILD)/obj $(BUILD)/tests:
	mkdir -p $@

# ==== the programs on it: solver/programs/NAME.c -> build/NAME ==============
$(BUILD)/obj/%.o: solver/programs/%.c $(wildcard solver/*.h) | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -c $< -o $@

all: $(BUILD)/ffsim $(BUILD)/ffsweep $(BUILD)/ffxdmf

$(BUILD)/ffsim: $(BUILD)/obj/ffsim.o $(BUILD)/libff.a
	$(CC) $(ALL_CFLAGS) $^ $(LDLIBS) -o $@

$(BUILD)/ffsweep: $(BUILD)/obj/ffsweep.o $(BUILD)/libff.a
	$(CC) $(ALL_CFLAGS) $^ $(LDLIBS) -o $@

$(BUILD)/ffxdmf: $(BUILD)/obj/ffxdmf.o $(BUILD)/libff.a
	$(CC) $(CFLAGS) $^ $(LDLIBS) -o $@

# work-precision diagram and benchmark program (make convergence, make bench)
$(BUILD)/ffconv: $(BUILD)/obj/ffconv.o $(BUILD)/libff.a
	$(CC) $(ALL_CFLAGS) $^ $(LDLIBS) -o $@

# ==== the renderers: figures/ -> build/ffplot, build/ffmovie, build/ffheat ==
# the drawing layer both ffplot and ffmovie draw with (figures/README.md);
# the renderers link the library for its output files (solver/ff_tmp.h)
DRAW_SRC := figures/plot.c figures/page.c figures/fields.c figures/sample.c figures/map.c \
            figures/curves.c figures/panel.c
FFPLOT_SRC := figures/ffplot.c $(DRAW_SRC) figures/axes.c figures/snapmaps.c figures/workprec.c
$(BUILD)/ffplot: $(FFPLOT_SRC) $(wildcard figures/*.h) $(BUILD)/libff.a | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -Ifigures -I/usr/include/plplot $(FFPLOT_SRC) \
	    $(BUILD)/libff.a $(LDLIBS) -lplplot -o $@

MOVIE_SRC := figures/ffmovie.c $(DRAW_SRC) figures/movie.c figures/ppm.c figures/vtk.c
$(BUILD)/ffmovie: $(MOVIE_SRC) $(wildcard figures/*.h) $(BUILD)/libff.a | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -Ifigures -I/usr/include/plplot $(MOVIE_SRC) $(BUILD)/libff.a \
	    $(LDLIBS) -lplplot -o $@

# heat maps of a 2-D study (make map)
$(BUILD)/ffheat: figures/ffheat.c figures/plot.c figures/plot.h $(BUILD)/libff.a | $(BUILD)/obj
	$(CC) $(ALL_CFLAGS) -Ifigures -I/usr/include/plplot figures/ffheat.c figures/plot.c \
	    $(BUILD)/libff.a $(LDLIBS) -lplplot -o $@

# ==== tests and make check ==================================================
TEST_SRC := $(wildcard tests/t*.c)
TEST_BIN := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))

$(BUILD)/tests/%: tests/%.c tests/tutil.h $(BUILD)/libff.a | $(BUILD)/tests
	$(CC) $(ALL_CFLAGS) $< $(BUILD)/libff.a $(LDLIBS) -lcmocka -o $@

# the movie and XDMF tests parse the VTK and XDMF files with libxml2 and
# run the programs
$(BUILD)/tests/t30_movie $(BUILD)/tests/t32_xdmf: FF_CFLAGS += -I/usr/include/libxml2
$(BUILD)/tests/t30_movie $(BUILD)/tests/t32_xdmf: LDLIBS += -lxml2

# ---- tests in tiers --------------------------------------------------------
# Each tier runs by name; make check runs them all.
#   test-unit      the kernels: tests/t0*.c (quadrature, elements, friction,
#                  R*, mesh, HDF5, scene files, eigen-solver); seconds
#   test-physics   the solver's physics: tests/t1*.c, t2*.c (rest state,
#                  conservation, traction, steady driver, Jacobian, ...)
#   test-programs  the programs: tests/t3*.c and the shell checks (CLI,
#                  viewers, estimate, continuation, robustness, heat map,
#                  scene fuzzing)
#   test-claims    the paper's claims on the CI panels, the figure layout,
#                  the orders rule and the estimate bounds (needs the panels)
#   test           the contributor's quick loop: test-unit and the cheapest
#                  physics and program checks
#   test-NAME      one test: NAME a cmocka test's prefix (test-t18) or a
#                  shell test (test-robust, test-cli, ...)
KERNEL_BIN  := $(filter $(BUILD)/tests/t0%,$(TEST_BIN))
PHYSICS_BIN := $(filter $(BUILD)/tests/t1% $(BUILD)/tests/t2%,$(TEST_BIN))
PROGRAM_BIN := $(filter $(BUILD)/tests/t3%,$(TEST_BIN))
PROGRAMS    := $(BUILD)/ffsim $(BUILD)/ffsweep $(BUILD)/ffxdmf $(BUILD)/ffmovie \
               $(BUILD)/ffplot $(BUILD)/ffheat
# the shell checks, each run as tests/NAME.sh with its argument
SHELL_TESTS := cli viewers estimate continue newton robust heat
SHELL_ARG_cli := $(BUILD)/ffsim
QUICK_BIN   := $(KERNEL_BIN) $(BUILD)/tests/t12_conserve $(BUILD)/tests/t16_newton \
               $(BUILD)/tests/t18_jacobian
run-bins = @set -e; for t in $(1); do echo "== $$t"; FF_BUILD=$(BUILD) $$t; done

test-unit: $(KERNEL_BIN)
	$(call run-bins,$(KERNEL_BIN))
test-physics: $(PROGRAMS) $(PHYSICS_BIN)
	$(call run-bins,$(PHYSICS_BIN))
test-programs: $(PROGRAMS) $(PROGRAM_BIN) $(BUILD)/tests/fuzz_scene $(BUILD)/tests/h5poke
	$(call run-bins,$(PROGRAM_BIN))
	@set -e; for s in $(SHELL_TESTS); do $(MAKE) --no-print-directory test-$$s; done
	@$(BUILD)/tests/fuzz_scene $(BUILD) $(FUZZ_SEED) $(FUZZ_CASES)
test-claims: claims figure-layout orders-rule bounds
test: $(PROGRAMS) $(QUICK_BIN)
	$(call run-bins,$(QUICK_BIN))
	@sh tests/cli.sh $(BUILD)/ffsim
	@sh tests/continue.sh $(BUILD)
	@sh tests/newton.sh $(BUILD)

# one test by name
.SECONDEXPANSION:
$(addprefix test-,$(SHELL_TESTS)): test-%: $(PROGRAMS) $(BUILD)/tests/h5poke
	@sh tests/$*.sh $(or $(SHELL_ARG_$*),$(BUILD))
test-t%: $(PROGRAMS) $$(addprefix $(BUILD)/tests/,$$(basename $$(notdir $$(wildcard tests/t$$*_*.c))))
	$(if $(filter $(BUILD)/tests/%,$^),,@echo "test-t$*: no tests/t$*_*.c" >&2; exit 2)
	$(call run-bins,$(filter $(BUILD)/tests/%,$^))

# every tier (make check runs them with the sanitizers and the SLURM test)
unit: test-unit test-physics test-programs figure-layout

check: deps deps-slurm
	@$(MAKE) --no-print-directory test-unit
	@$(MAKE) --no-print-directory test-physics
	@$(MAKE) --no-print-directory test-programs
	@$(MAKE) --no-print-directory sanitize-quick
	@$(MAKE) --no-print-directory -j2 claims
	@$(MAKE) --no-print-directory figure-layout
	@$(MAKE) --no-print-directory orders-rule
	@$(MAKE) --no-print-directory -j2 bounds
	@$(MAKE) --no-print-directory slurm-check

# Figure layout (part of test-claims): each figure kind drawn from its small
# fixture $(BUILD)/figure_layout/data/KIND.h5; no text box may overlap
# another or a frame, or leave the page (tests/figures.sh, tests/boxes.awk).
# The fixtures are the CI panels reduced to what a figure reads
# (tests/make_fixtures.py), plus a layout-only work-precision stand-in.
LAYOUT_DATA := $(BUILD)/figure_layout/data
$(LAYOUT_DATA)/made: tests/make_fixtures.py $(foreach k,fig2a fig2b fig2c fig3a fig3b eos,$(BUILD)/ci_$(k).h5)
	@mkdir -p $(@D)
	/usr/bin/python3 tests/make_fixtures.py $(BUILD) $(@D) && touch $@
figure-layout: $(BUILD)/ffplot $(LAYOUT_DATA)/made
	@sh tests/figures.sh $(BUILD)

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

# a claims program: tests/claims_NAME.c on the shared driver (tests/claims.c),
# the panel reader (figures/panel.c) and the library's mesh geometry
$(BUILD)/claims_%: tests/claims_%.c tests/claims.c tests/claims.h figures/panel.c figures/panel.h \
                   $(BUILD)/libff.a
	$(CC) $(ALL_CFLAGS) -Ifigures -Itests $< tests/claims.c figures/panel.c $(BUILD)/libff.a \
	    $(LDLIBS) -o $@

# ---- sanitizers ---------------------------------------------------------
# make sanitize: the unit suite, the CLI and robustness checks and short
# runs (every friction law, a sweep, a movie frame) built with ASan and
# UBSan under build/san/; any report fails (tests/sanitize.sh; leaks inside
# libraries are listed, with reasons, in tests/lsan.supp).  Slow (about 3x
# the unit suite).  make sanitize-quick (part of make check): the CLI and
# robustness checks only.
SAN_CFLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined \
              -fno-sanitize-recover=all
SAN_BUILD := $(BUILD)/san
sanitize: deps
	@$(MAKE) --no-print-directory BUILD=$(SAN_BUILD) CFLAGS='$(SAN_CFLAGS)' san-programs san-tests
	@sh tests/sanitize.sh $(SAN_BUILD) full
sanitize-quick: deps
	@$(MAKE) --no-print-directory BUILD=$(SAN_BUILD) CFLAGS='$(SAN_CFLAGS)' san-programs
	@sh tests/sanitize.sh $(SAN_BUILD) quick
san-programs: $(BUILD)/ffsim $(BUILD)/ffsweep $(BUILD)/ffmovie $(BUILD)/ffxdmf $(BUILD)/ffplot $(BUILD)/ffheat \
              $(BUILD)/tests/h5poke
san-tests: $(TEST_BIN)

# hand-edits of result files for tests/robust.sh (mutated checkpoints)
$(BUILD)/tests/h5poke: tests/h5poke.c | $(BUILD)/tests
	$(CC) $(ALL_CFLAGS) $< $(LDLIBS) -o $@

# ---- scene-file fuzzing ----------------------------------------------------
# Mutated copies of the committed params files (seeded, deterministic),
# judged by an oracle that knows what each mutation does: a valid file
# runs, an invalid one stops with exit 2 and FILE:LINE, leaving nothing.
$(BUILD)/tests/fuzz_scene: tests/fuzz_scene.c | $(BUILD)/tests
	$(CC) $(ALL_CFLAGS) $< -o $@
fuzz: $(BUILD)/ffsim $(BUILD)/ffsweep $(BUILD)/tests/fuzz_scene $(BUILD)/tests/h5poke
	$(BUILD)/tests/fuzz_scene $(BUILD) $(FUZZ_SEED) $(FUZZ_CASES)
FUZZ_SEED ?= 12
FUZZ_CASES ?= 200

# The SLURM back end on a single-node cluster started for the test (root).
slurm-check: deps deps-slurm $(BUILD)/ffsweep $(BUILD)/ffxdmf
	@sh tests/slurm.sh $(BUILD)

# ==== pipelines =============================================================
# ---- where the solver runs -----------------------------------------------
# LAUNCH prefixes every solver command (ffsweep per curve, ffsim per movie
# and per stability row); empty, they run here.  SLURM=1 makes each one
# SLURM task (figures/slurm_step.sh: srun -n1 -c1 --exact, named after the target,
# its stderr in $(BUILD)/slurm/JOB.STEP.NAME.err): a job step when make runs
# inside an allocation (sbatch -n N figures/make.sbatch TARGET...), a job of
# its own otherwise.  SRUN_OPTS: more srun options (-t, -p, --mem-per-cpu).
# Merging and plotting stay with make (seconds).
SLURM =
SRUN_OPTS =
LAUNCH = $(if $(SLURM),sh figures/slurm_step.sh $(BUILD)/slurm $@ $(SRUN_OPTS) --)

# ---- figure panels -------------------------------------------------------
# A panel file params/NAME.ini lists its curves as [curve ID] sections; each
# curve is one continuation run (ffsweep), curves run in parallel under
# make -j, and the panel HDF5 gathers them, one group per curve.
curves = $(shell sed -n 's/^\[curve \(.*\)\]/\1/p' params/$(1).ini)

# panel_as(NAME, OUT, FLAGS): params/NAME.ini -> build/OUT/CURVE.h5 (one
# ffsweep FLAGS each) -> build/OUT.h5 (and its XDMF);
# panel(NAME): panel_as(NAME, NAME, )
define panel_as
$(BUILD)/$(2)/%.h5: params/$(1).ini $(BUILD)/ffsweep
	@mkdir -p $$(@D)
	$$(LAUNCH) $(BUILD)/ffsweep $$< $(3)--curve $$* -o $$@

$(BUILD)/$(2).h5: $$(foreach c,$$(call curves,$(1)),$(BUILD)/$(2)/$$(c).h5) $(BUILD)/ffxdmf
	sh figures/merge.sh $$@ $$(filter %.h5,$$^)
	$(BUILD)/ffxdmf $$@
endef
panel = $(call panel_as,$(1),$(1),)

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
$(eval $(call panel,readings_ncc_band))  # issue 11: readings the paper
$(eval $(call panel,readings_stickslip)) # leaves open (make readings)
$(eval $(call panel,map_uniform))   # issue 16: a 2-D map (make map)
$(eval $(call panel,ci_slurm))      # issue 16: make slurm-check's panel

# figure(NAME): build/NAME.h5 -> build/figures/NAME.pdf + .png
define figure
$(BUILD)/figures/$(1).pdf: $(BUILD)/$(1).h5 $(BUILD)/ffplot
	@mkdir -p $$(@D)
	$(BUILD)/ffplot $(1) $$< $(BUILD)/figures/$(1)
endef
FIGURES := fig2a fig2b fig2c fig2c_band fig3a fig3b eos
$(foreach f,$(FIGURES),$(eval $(call figure,$(f))))

figures: deps $(foreach f,$(FIGURES),$(BUILD)/figures/$(f).pdf) $(BUILD)/fig2c_ncc.h5

# ---- studies beyond the paper -----------------------------------------------
# A map: a panel whose curves differ in one model number, drawn as heat
# maps of E and |V| over (swept key) x (that number) by ffheat, with the
# per-row maximum of E as a table (.txt).  make map: E over zeta x alpha,
# uniform friction (params/map_uniform.ini): the study to scale up on a
# cluster (README "Running on a SLURM cluster").
MAPS := map_uniform
$(foreach m,$(MAPS),$(BUILD)/figures/$(m).pdf): $(BUILD)/figures/%.pdf: $(BUILD)/%.h5 $(BUILD)/ffheat
	@mkdir -p $(@D)
	$(BUILD)/ffheat $< $(BUILD)/figures/$*
map: deps $(foreach m,$(MAPS),$(BUILD)/figures/$(m).pdf)
	@for m in $(MAPS); do echo "== $$m"; cat $(BUILD)/figures/$$m.txt; done

# Robustness of the steady driver: the hard points of issue 10 as sweeps
# (fine + coarse mesh, continuation); prints the converged count per curve.
ROBUST := robust_uniform robust_stickslip robust_propelled
robustness: deps $(foreach r,$(ROBUST),$(BUILD)/$(r).h5) $(BUILD)/ffplot
	@for r in $(ROBUST); do echo "== $$r"; $(BUILD)/ffplot stats $(BUILD)/$$r.h5; done

# The same points, each from the rest state (ffsweep --cold): what the
# continuation saves, and that every steady state is reachable without one.
$(foreach r,$(ROBUST),$(eval $(call panel_as,$(r),$(r)_cold,--cold )))
robustness-cold: deps $(foreach r,$(ROBUST),$(BUILD)/$(r)_cold.h5) $(BUILD)/ffplot
	@for r in $(ROBUST); do echo "== $$r (cold)"; $(BUILD)/ffplot stats $(BUILD)/$${r}_cold.h5; done

# Readings the paper leaves open that could change a DISAGREES verdict
# (paper/claims_*.tsv): the neural-crest point's band width, the stick-slip
# corner; prints the panels' numbers.
READINGS := readings_ncc_band readings_stickslip
readings: deps $(foreach r,$(READINGS),$(BUILD)/$(r).h5) $(BUILD)/ffplot
	@for r in $(READINGS); do echo "== $$r"; $(BUILD)/ffplot stats $(BUILD)/$$r.h5; done

# Work-precision diagram (ffconv, figures/workprec.c), and the benchmark
# (see README).
convergence: deps $(BUILD)/ffconv $(BUILD)/ffplot
	@mkdir -p $(BUILD)/figures
	$(BUILD)/ffconv convergence params/convergence.ini $(BUILD)/figures/convergence
	$(BUILD)/ffplot convergence $(BUILD)/figures/convergence.h5 $(BUILD)/figures/convergence

bench: deps $(BUILD)/ffconv $(BUILD)/ffsweep $(BUILD)/ffplot
	$(BUILD)/ffconv bench params/convergence.ini
	@sh figures/bench.sh $(MAKE) $(BUILD) $(FIGURES) fig2c_ncc

# ---- movies --------------------------------------------------------------
# MOVIES: what `make movies` makes (movie6 uses the self-propelled friction).
MOVIES := movie1 movie2 movie3 movie4 movie5 movie6

# Movie 1 is a transient run writing frames; movies 2-6 are sweep panels
# (one curve, snapshots = all, no error estimate).
$(BUILD)/movie1.h5: params/movie1.ini $(BUILD)/ffsim
	$(LAUNCH) $(BUILD)/ffsim $< -o $@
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

# ---- row studies: stability, tail, order -----------------------------------
# Row studies: one ffsim run per row of a table (name, what, overrides of
# params/stability.ini; figures/stability_row.sh), one make rule each, so
# rows run in parallel under -j.  $(call row_runs,DIR,TABLE,TIMEOUT_S)
# defines DIR_ROWS and the rule for $(BUILD)/DIR/ROW.row.
define row_runs
$(1)_ROWS := $$(shell sed -n '/^[^\#]/s/\t.*//p' $(2))
$(BUILD)/$(1)/%.row: $(2) params/stability.ini $(BUILD)/ffsim
	@mkdir -p $$(@D)
	@$$(LAUNCH) sh figures/stability_row.sh $(BUILD)/ffsim $(2) $$* $$(@D) $(3) > $$@.tmp && mv $$@.tmp $$@
	@echo "$(1): $$* done"
endef

# Stability on stiff and extreme cases (params/stability.tsv), gathered
# into build/stability.md.
$(eval $(call row_runs,stability,params/stability.tsv,600))
$(BUILD)/stability.md: $(foreach r,$(stability_ROWS),$(BUILD)/stability/$(r).row)
	sh figures/stability_table.sh $^ > $@.tmp && mv $@.tmp $@
stability: deps $(BUILD)/stability.md
	@cat $(BUILD)/stability.md

# The rear tail of stick-slip at alpha = 1, v* = 3e-3 in physical time under
# refinement of mesh and dt (params/tail_study.tsv).
$(eval $(call row_runs,tail_study,params/tail_study.tsv,7200))
$(BUILD)/tail_study.md: $(foreach r,$(tail_study_ROWS),$(BUILD)/tail_study/$(r).row)
	sh figures/stability_table.sh $^ > $@.tmp && mv $@.tmp $@
tail-study: deps $(BUILD)/tail_study.md
	@cat $(BUILD)/tail_study.md

# Observed order of convergence of V and E at zeta = 100 (params/order_study.tsv,
# sequences in params/order_sequences.tsv).
$(eval $(call row_runs,order_study,params/order_study.tsv,3600))
$(BUILD)/order_study.md: params/order_sequences.tsv figures/order_table.sh $(foreach r,$(order_study_ROWS),$(BUILD)/order_study/$(r).row)
	sh figures/order_table.sh params/order_sequences.tsv $(BUILD)/order_study > $@.tmp && mv $@.tmp $@
order-study: deps $(BUILD)/order_study.md
	@cat $(BUILD)/order_study.md

# ---- observed orders -------------------------------------------------------
# Observed order on three meshes (issue 11 item 5): for each panel, the
# ends, the optimum (largest E) and the stiffest points of every curve
# (figures/orders.py) re-solved on a mesh finer by sweep.coarsen (mesh.h,
# mesh.h_edge / sqrt 2; one ffsweep per curve, no coarse twin: the panel's
# is reused), against the panel mesh and its coarse twin from the panel
# HDF5.  One rule per panel ($(BUILD)/orders/PANEL.tsv); the panels are read
# from ORDERS_IN (default $(BUILD), where they are built if missing; another
# directory must hold them); ORDERS_FLAGS: more ffsweep flags (-s KEY=VALUE).
ORDERS_IN ?= $(BUILD)
ORDERS_FLAGS ?=
ORDERS_CI := ci_fig2a ci_fig2b ci_fig2c ci_fig2c_ncc ci_fig3a ci_fig3b ci_eos
ORDERS_FULL := fig2a fig2b fig2c fig2c_band fig2c_ncc fig3a fig3b eos
define orders_panel
$(BUILD)/orders/$(1).tsv: $(ORDERS_IN)/$(1).h5 params/$(1).ini $(BUILD)/ffsweep figures/orders.py
	@mkdir -p $$(@D)
	$$(LAUNCH) /usr/bin/python3 figures/orders.py solve $(BUILD)/ffsweep params/$(1).ini \
	    $$< $(BUILD)/orders/$(1) $$@ $(ORDERS_FLAGS)
endef
$(foreach p,$(ORDERS_CI) $(ORDERS_FULL),$(eval $(call orders_panel,$(p))))
$(BUILD)/orders.md: figures/orders.py $(foreach p,$(ORDERS_CI),$(BUILD)/orders/$(p).tsv)
	/usr/bin/python3 figures/orders.py table $(filter %.tsv,$^) > $@.tmp && mv $@.tmp $@
$(BUILD)/orders_full.md: figures/orders.py $(foreach p,$(ORDERS_FULL),$(BUILD)/orders/$(p).tsv)
	/usr/bin/python3 figures/orders.py table $(filter %.tsv,$^) > $@.tmp && mv $@.tmp $@
orders: deps $(BUILD)/orders.md
	@cat $(BUILD)/orders.md
orders-full: deps $(BUILD)/orders_full.md
	@cat $(BUILD)/orders_full.md

# The error estimates' orders and floors in params/ follow from measured
# rows by figures/orders.py rule: paper/orders_full.tsv (make orders-full)
# and paper/orders_ci.tsv (make orders), committed with the commit that
# measured them.  make check verifies params/ against them (orders-rule)
# and tests the estimate out of sample (bounds): the stiffest point for the
# mesh of every CI curve re-solved on a mesh finer by c^2 = 2, where the
# panel's estimate must be at least |Q_h - Q_{h/2}| (orders.py bound;
# build/bounds.md).  One rule per panel ($(BUILD)/bounds/PANEL.tsv).
ORDERS_EVIDENCE := paper/orders_full.tsv paper/orders_ci.tsv
orders-rule: figures/orders.py $(ORDERS_EVIDENCE)
	@mkdir -p $(BUILD) && /usr/bin/python3 figures/orders.py rule --check params \
	    $(ORDERS_EVIDENCE) > $(BUILD)/orders_rule.txt; s=$$?; \
	    tail -n 1 $(BUILD)/orders_rule.txt; exit $$s
define bound_panel
$(BUILD)/bounds/$(1).tsv: $(BUILD)/$(1).h5 params/$(1).ini $(BUILD)/ffsweep figures/orders.py
	@mkdir -p $(BUILD)/bounds
	$$(LAUNCH) /usr/bin/python3 figures/orders.py solve --levels 2 --roles stiff-mesh \
	    $(BUILD)/ffsweep params/$(1).ini $$< $(BUILD)/bounds/$(1) $$@ -q
endef
$(foreach p,$(ORDERS_CI),$(eval $(call bound_panel,$(p))))
bounds: $(foreach p,$(ORDERS_CI),$(BUILD)/bounds/$(p).tsv)
	@/usr/bin/python3 figures/orders.py bound $^ > $(BUILD)/bounds.md.tmp; \
	    s=$$?; mv $(BUILD)/bounds.md.tmp $(BUILD)/bounds.md; tail -n 3 $(BUILD)/bounds.md; exit $$s

# ---- the reproduction report ---------------------------------------------
# paper/gen.py writes every number, table and figure of the report under
# build/paper/gen/ from the panels (HDF5) and the claims programs' output;
# paper/reproduction.tex (prose only) inputs them.  The PDF is typeset
# under a temporary job name and renamed; its pages are also written as
# PNG (build/paper/pages/page-N.png, 80 dpi) to look at.
PANELS ?= full
CLAIM_PROGS := $(foreach k,fig2a fig2b fig2c fig3a fig3b eos,$(BUILD)/claims_$(k))
paper: deps paper-deps $(BUILD)/ffplot $(CLAIM_PROGS)
	@mkdir -p $(BUILD)/paper/pages
	/usr/bin/python3 paper/gen.py $(BUILD) $(PANELS) $(BUILD)/paper/gen
	cp paper/reproduction.tex $(BUILD)/paper/reproduction.tex
	@cd $(BUILD)/paper && for pass in 1 2; do \
	    pdflatex -interaction=nonstopmode -halt-on-error -jobname=reproduction.tmp \
	        reproduction.tex > latex.log 2>&1 || { tail -30 latex.log; exit 1; }; done
	mv $(BUILD)/paper/reproduction.tmp.pdf $(BUILD)/paper/reproduction.pdf
	rm -f $(BUILD)/paper/pages/page-*.png
	pdftoppm -png -r 80 $(BUILD)/paper/reproduction.pdf $(BUILD)/paper/pages/page
	@echo "paper: $(BUILD)/paper/reproduction.pdf ($$(ls $(BUILD)/paper/pages | wc -l) pages)"

# ==== housekeeping ===========================================================
# Temporaries of runs killed by SIGKILL (OUT.tmp.PID next to OUT; SIGINT,
# SIGTERM and SIGHUP remove their own): make clean-tmp removes them under
# build/ and keeps the results.
clean-tmp:
	find $(BUILD) -name '*.tmp.[0-9]*' -type f -print -delete 2>/dev/null || true

clean:
	rm -rf $(BUILD)
