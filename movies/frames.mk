# movies/frames.mk: the frames, VTK series, mp4 and still of ONE movie,
# from its HDF5 results.  Called by the top-level Makefile (make movies)
# once the results exist and their frame count is known:
#
#   make -f movies/frames.mk MOVIE=movie2 IN=build/movie2.h5 \
#        OUT=build/movies/movie2 N=33 FPS=4 FFMOVIE=build/ffmovie
#
# One rule per frame, so the frames render in parallel under make -j (the
# jobserver is shared with the calling make); each prints a progress line.
# FFMPEG (default: ffmpeg on the PATH) empty: no mp4.

FFMPEG ?= $(shell command -v ffmpeg 2>/dev/null)
ifeq ($(strip $(N)),)
$(error frames.mk: N (the number of frames) is not set)
endif

FRAMES := $(shell i=0; while [ $$i -lt $(N) ]; do printf '%04d ' $$i; i=$$((i+1)); done)
PPM := $(FRAMES:%=$(OUT)/frame_%.ppm)
VTU := $(FRAMES:%=$(OUT)/frame_%.vtu)

.PHONY: all prune
all: $(OUT)/$(MOVIE).pvd $(OUT)/$(MOVIE).png $(if $(FFMPEG),$(OUT)/$(MOVIE).mp4)
	@echo "$(MOVIE): $(N) frames, VTK series $(OUT)/$(MOVIE).pvd, still $(OUT)/$(MOVIE).png$(if $(FFMPEG),$(comma) $(OUT)/$(MOVIE).mp4, (no ffmpeg: no mp4))"
comma := ,

# a pattern rule with two targets: one ffmovie run makes both
$(OUT)/frame_%.ppm $(OUT)/frame_%.vtu: $(IN) $(FFMOVIE)
	@mkdir -p $(OUT)
	@echo "$(MOVIE): frame $$((1$* - 10000 + 1))/$(N)"
	@$(FFMOVIE) frame $(MOVIE) $(IN) $* $(OUT)

# frames left over from an earlier run with more frames
prune:
	@for f in $(OUT)/frame_*.ppm $(OUT)/frame_*.vtu; do \
	    [ -e "$$f" ] || continue; \
	    k=$$(basename "$$f" | sed 's/^frame_\([0-9]*\)\..*/\1/'); \
	    case " $(FRAMES) " in *" $$k "*) ;; *) rm -f "$$f" ;; esac; \
	done

$(OUT)/$(MOVIE).pvd: $(VTU) | prune
	@$(FFMOVIE) index $(MOVIE) $(IN) $(OUT)

$(OUT)/$(MOVIE).png: $(IN) $(FFMOVIE)
	@mkdir -p $(OUT)
	@$(FFMOVIE) still $(MOVIE) $(IN) $@

$(OUT)/$(MOVIE).mp4: $(PPM) | prune
	@$(FFMPEG) -loglevel error -y -framerate $(FPS) -i $(OUT)/frame_%04d.ppm \
	    -frames:v $(N) -c:v libx264 -pix_fmt yuv420p -crf 18 $@.tmp.mp4 && \
	    mv $@.tmp.mp4 $@ || { rm -f $@.tmp.mp4; exit 1; }
