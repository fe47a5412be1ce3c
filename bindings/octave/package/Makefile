# Builds motionlab_mex.mex, the one MEX gateway of the motionlab Octave
# package. `pkg install` runs `make` here (with MKOCTFILE set) and installs
# the .mex beside the ml_*.m wrappers of inst/.
#
# Default: compiles the motionlab core shipped in core/ together with the
# gateway in mex/, with the offscreen renderer in core/render/ (the ml_plot_*
# figures). Needs a C++17 compiler, Eigen 3.3+, NLopt and libpng, FreeType
# optional (Debian: liboctave-dev libeigen3-dev libnlopt-dev libnlopt-cxx-dev
# libpng-dev libfreetype-dev). The GL libraries (OSMesa or EGL) are opened at
# run time, not linked.
#
# MOTIONLAB_PREFIX=P links the static core of an installed motionlab of the
# same version instead (`cmake --install build --prefix P` puts the headers
# in P/include and libmotionlab_core.a, libmotionlab_render.a in P/lib): only the gateway is
# compiled, which saves minutes when a build of the core exists already.
#   MOTIONLAB_PREFIX=$HOME/opt/motionlab octave --eval 'pkg install motionlab-X.Y.Z.tar.gz'

MKOCTFILE ?= mkoctfile
VERSION := $(shell sed -n 's/^Version:[[:space:]]*//p' ../DESCRIPTION)

EIGEN_CFLAGS ?= $(shell pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
NLOPT_LIBS ?= $(shell pkg-config --libs nlopt 2>/dev/null || echo -lnlopt)
# mkoctfile's own flags without -g (debug info for Eigen-heavy code makes the
# compile slower and the .mex ten times larger), C++17, and no asserts, as in
# the CMake Release build.
ML_CXXFLAGS ?= $(filter-out -g,$(shell $(MKOCTFILE) -p CXXFLAGS)) -std=c++17 -DNDEBUG

# The renderer (core/render, the ml_plot_* figures) needs libpng; FreeType
# is optional (without it text uses a built-in bitmap font). ML_RENDERER=0
# builds the MEX without it: ml_plot_* then fail with "unknown command".
PNG_CFLAGS ?= $(shell pkg-config --cflags libpng 2>/dev/null)
PNG_LIBS ?= $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng)
FT_CFLAGS ?= $(shell pkg-config --cflags freetype2 2>/dev/null)
FT_LIBS ?= $(shell pkg-config --libs freetype2 2>/dev/null)
ML_RENDERER ?= $(if $(shell pkg-config --exists libpng 2>/dev/null && echo y; test -f /usr/include/png.h && echo y),1,0)

MEX_SRC := $(sort $(wildcard mex/*.cpp))
ifneq ($(ML_RENDERER),1)
  MEX_SRC := $(filter-out mex/mod_render.cpp,$(MEX_SRC))
endif
MEX_OBJ := $(MEX_SRC:.cpp=.o)

ifeq ($(strip $(MOTIONLAB_PREFIX)),)
  CORE_INC := core/include
  CORE_SRC := $(sort $(wildcard core/src/*.cpp))
  CORE_OBJ := $(CORE_SRC:.cpp=.o)
  CORE_LINK := $(CORE_OBJ)
  CORE_HDR := $(wildcard core/include/motionlab/*.hpp core/src/*.hpp)
  ifeq ($(ML_RENDERER),1)
    RENDER_SRC := $(sort $(wildcard core/render/*.cpp))
    RENDER_OBJ := $(RENDER_SRC:.cpp=.o)
    RENDER_LINK := $(RENDER_OBJ) $(PNG_LIBS) $(FT_LIBS) -ldl
    RENDER_DEFS := $(if $(strip $(FT_LIBS)),-DMOTIONLAB_HAVE_FREETYPE=1)
  endif
else
  CORE_INC := $(MOTIONLAB_PREFIX)/include
  CORE_LINK := $(firstword $(wildcard $(MOTIONLAB_PREFIX)/lib/libmotionlab_core.a \
                 $(MOTIONLAB_PREFIX)/lib64/libmotionlab_core.a $(MOTIONLAB_PREFIX)/lib/*/libmotionlab_core.a))
  ifeq ($(CORE_LINK),)
    $(error MOTIONLAB_PREFIX=$(MOTIONLAB_PREFIX) has no lib/libmotionlab_core.a (make one with: cmake --install build --prefix DIR))
  endif
  # The gateway is compiled against the prefix's headers: they must be the
  # ones of this package's version.
  PREFIX_VERSION := $(shell sed -n 's/^set(PACKAGE_VERSION "\(.*\)")/\1/p' \
                      $(wildcard $(MOTIONLAB_PREFIX)/lib*/cmake/motionlab/motionlabConfigVersion.cmake \
                                 $(MOTIONLAB_PREFIX)/lib/*/cmake/motionlab/motionlabConfigVersion.cmake))
  ifneq ($(firstword $(PREFIX_VERSION)),$(VERSION))
    $(error MOTIONLAB_PREFIX=$(MOTIONLAB_PREFIX) holds motionlab '$(firstword $(PREFIX_VERSION))', this package is $(VERSION))
  endif
  CORE_OBJ :=
  CORE_HDR := $(wildcard $(CORE_INC)/motionlab/*.hpp)
  # The prefix's renderer library, when it was built with one; it links
  # FreeType when its CMake targets say so.
  ifeq ($(ML_RENDERER),1)
    RENDER_LIB := $(firstword $(wildcard $(MOTIONLAB_PREFIX)/lib/libmotionlab_render.a \
                    $(MOTIONLAB_PREFIX)/lib64/libmotionlab_render.a $(MOTIONLAB_PREFIX)/lib/*/libmotionlab_render.a))
    ifeq ($(RENDER_LIB),)
      ML_RENDERER := 0
      MEX_SRC := $(filter-out mex/mod_render.cpp,$(MEX_SRC))
      MEX_OBJ := $(MEX_SRC:.cpp=.o)
    else
      PREFIX_FT := $(shell grep -l Freetype $(wildcard $(MOTIONLAB_PREFIX)/lib*/cmake/motionlab/motionlabTargets.cmake \
                     $(MOTIONLAB_PREFIX)/lib/*/cmake/motionlab/motionlabTargets.cmake) 2>/dev/null)
      RENDER_LINK := $(RENDER_LIB) $(PNG_LIBS) $(if $(PREFIX_FT),$(FT_LIBS)) -ldl
    endif
  endif
endif

# MOTIONLAB_MEX_OBJECTS (with MOTIONLAB_PREFIX): the gateway's objects
# compiled elsewhere from these same sources (the CMake build's motionlab_mex
# target); they are linked as they are and nothing is compiled.
# tools/check_octave_package.sh uses it to reuse build/.
ifneq ($(strip $(MOTIONLAB_MEX_OBJECTS)),)
  ifeq ($(strip $(MOTIONLAB_PREFIX)),)
    $(error MOTIONLAB_MEX_OBJECTS needs MOTIONLAB_PREFIX, the core the objects were compiled against)
  endif
  MEX_OBJ := $(if $(filter 1,$(ML_RENDERER)),$(MOTIONLAB_MEX_OBJECTS),$(filter-out %mod_render.cpp.o,$(MOTIONLAB_MEX_OBJECTS)))
endif

all: motionlab_mex.mex

motionlab_mex.mex: $(MEX_OBJ) $(CORE_OBJ) $(RENDER_OBJ)
	$(MKOCTFILE) --mex -o $@ $(MEX_OBJ) $(RENDER_LINK) $(CORE_LINK) $(NLOPT_LIBS)

mex/%.o: mex/%.cpp $(wildcard mex/*.hpp) $(CORE_HDR)
	CXXFLAGS='$(ML_CXXFLAGS)' $(MKOCTFILE) --mex -c $< -o $@ -I$(CORE_INC) $(EIGEN_CFLAGS)

core/render/%.o: core/render/%.cpp $(CORE_HDR) $(wildcard core/render/*.hpp)
	CXXFLAGS='$(ML_CXXFLAGS)' $(MKOCTFILE) -c $< -o $@ -Icore/include -Icore/render $(EIGEN_CFLAGS) \
	  $(PNG_CFLAGS) $(FT_CFLAGS) $(RENDER_DEFS)

core/src/%.o: core/src/%.cpp $(CORE_HDR)
	CXXFLAGS='$(ML_CXXFLAGS)' $(MKOCTFILE) -c $< -o $@ -Icore/include -Icore/src $(EIGEN_CFLAGS)

clean:
	rm -f mex/*.o core/src/*.o core/render/*.o motionlab_mex.mex

.PHONY: all clean
