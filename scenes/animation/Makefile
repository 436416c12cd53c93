# Compile each animation once, render every frame in parallel, assemble the frames into an
# animated GIF. Needs rsc and rsrun (the build's, unless RSC/RSRUN say otherwise) and
# oiiotool (Debian openimageio-tools). See docs/animation.md.
#   make -j2            everything
#   make bounce.gif     one animation
ROOT := $(abspath ../..)
RSC ?= $(ROOT)/build/rsc/rsc
RSRUN ?= $(ROOT)/build/rsrun/rsrun

all: bounce.gif flyby.gif

# rsc writes the scene file and a make rule naming every file it read, so editing the script,
# an included file or a picture recompiles it.
%.rsb: %.ray
	$(RSC) -q $< -o $@ --depfile $*.d
-include bounce.d flyby.d

# bounce.ray renders its own 24 jobs (one per frame); rsrun --makefile turns them into one
# target per picture, each re-rendered only when its job changed.
bounce.mk: bounce.rsb
	$(RSRUN) bounce.rsb --makefile -C bounce-frames > $@
include bounce.mk

bounce.gif: $(BOUNCE_PICTURES)
	oiiotool $(BOUNCE_PICTURES) --siappendall --attrib:type=rational FramesPerSecond 12/1 -o $@

# flyby.ray renders one job; the frames are times 0..31 of it.
FLYBY_FRAMES := $(shell seq -f 'flyby-frames/flyby%04g.png' 0 31)
$(FLYBY_FRAMES): flyby-frames/flyby%.png: flyby.rsb
	@mkdir -p flyby-frames
	$(RSRUN) flyby.rsb --quiet --time $$(echo $* | sed 's/^0*\([0-9]\)/\1/') -o $@

flyby.gif: $(FLYBY_FRAMES)
	oiiotool $(FLYBY_FRAMES) --siappendall --attrib:type=rational FramesPerSecond 12/1 -o $@

clean:
	rm -rf *.rsb *.rsb.stamps *.d *.mk bounce-frames flyby-frames bounce.gif flyby.gif

.PHONY: all clean
