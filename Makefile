# The C library as C libraries are installed.
#
#   make          builds in $(REL) (target/release, or $CARGO_TARGET_DIR/release):
#                   libjm.a             cargo rustc --crate-type staticlib with
#                                       feature capi (a Rust dependent builds
#                                       neither library), debug info stripped
#                   libjm.so.$(VERSION)  linked from libjm.a, SONAME
#                                       libjm.so.$(MAJOR), every symbol versioned
#                                       JM_$(MAJOR) (jm.map)
#                   libjm.so.$(MAJOR)    -> libjm.so.$(VERSION) (the loader's name)
#                   libjm.so            -> libjm.so.$(MAJOR) (the linker's, -ljm)
#                 Each is a file target: cargo runs again only when a Rust
#                 source, a manifest, Cargo.lock or build.rs is newer than libjm.a.
#   make install PREFIX=/usr/local [DESTDIR=...]
#                 copies exactly what `make` built (building it first if it is
#                 not up to date) into $(LIBDIR): libjm.so.$(VERSION) with its
#                 links libjm.so.$(MAJOR) and libjm.so, and libjm.a; the headers
#                 jmInclude.h, hirdls.h, jmShaper.h, jmOnline.h and jmLimited.h into
#                 $(INCLUDEDIR);
#                 $(LIBDIR)/pkgconfig/jm.pc
#   make uninstall PREFIX=... [DESTDIR=...]
#   make check    the README's test command, cargo test --release --all-features
#                 (every Rust test, the doctests, and the C suite under valgrind)
#   make wheel [PYTHON=python3]
#                 the Python package as one wheel, $(REL)/wheels/
#                 jm_trajectories-$(PYVERSION)-cp39-abi3-<platform>.whl: pip wheel
#                 --no-deps (maturin, with cargo's progress shown), the
#                 directory's older jm wheels removed first; the extension is
#                 abi3, so the one wheel serves every CPython from 3.9 on
#   make clean    cargo clean
#
# Then: cc prog.c $(pkg-config --cflags --libs jm)

PREFIX ?= /usr/local
DESTDIR ?=
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
CARGO ?= cargo
PYTHON ?= python3
# The Python package's own version (its wheel's name).
PYVERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' python/pyproject.toml | head -n 1)
CC ?= cc
STRIP ?= strip
VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)
MAJOR := $(firstword $(subst ., ,$(VERSION)))
# Cargo's target directory, as cargo itself chooses it from the environment.
TARGET_DIR ?= $(or $(CARGO_TARGET_DIR),target)
REL := $(TARGET_DIR)/release
A := $(REL)/libjm.a
SO := $(REL)/libjm.so.$(VERSION)
SONAME := $(REL)/libjm.so.$(MAJOR)
LINK := $(REL)/libjm.so

# What the library is built from: the Rust sources of the crate and of any
# workspace crates beside it, their manifests, the lock file and build.rs.
RUST_SOURCES := $(shell find $(wildcard src crates/*/src) -name '*.rs' 2>/dev/null)
LIB_INPUTS := $(RUST_SOURCES) Cargo.toml Cargo.lock build.rs \
  $(wildcard crates/*/Cargo.toml crates/*/build.rs)

.PHONY: all check install uninstall clean wheel

all: $(A) $(SO) $(SONAME) $(LINK)

$(A): $(LIB_INPUTS)
	$(CARGO) rustc --release --lib --features capi --crate-type staticlib \
	  --target-dir $(TARGET_DIR)
	$(STRIP) --strip-debug $@

# rustc's own version script wins when it links a cdylib, so the shared
# library is linked from the static one, with jm.map (as zlib-rs does).
$(SO): $(A) jm.map
	$(CC) -shared -o $@ -Wl,--whole-archive $(A) -Wl,--no-whole-archive \
	  -Wl,--version-script=jm.map -Wl,-soname,libjm.so.$(MAJOR) -Wl,--gc-sections \
	  -lpthread -ldl -lm -lc
	$(STRIP) --strip-debug $@

$(SONAME): $(SO)
	ln -sf libjm.so.$(VERSION) $@

$(LINK): $(SONAME)
	ln -sf libjm.so.$(MAJOR) $@

check:
	$(CARGO) test --release --all-features

install: all
	install -d $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(INCLUDEDIR)
	install -m 755 $(SO) $(DESTDIR)$(LIBDIR)/libjm.so.$(VERSION)
	ln -sf libjm.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libjm.so.$(MAJOR)
	ln -sf libjm.so.$(MAJOR) $(DESTDIR)$(LIBDIR)/libjm.so
	install -m 644 $(A) $(DESTDIR)$(LIBDIR)/libjm.a
	install -m 644 include/jmInclude.h include/hirdls.h include/jmShaper.h include/jmOnline.h \
	  include/jmLimited.h \
	  $(DESTDIR)$(INCLUDEDIR)/
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' -e 's|@VERSION@|$(VERSION)|' \
	    jm.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/jm.pc

uninstall:
	rm -f $(DESTDIR)$(LIBDIR)/libjm.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libjm.so.$(MAJOR) \
	  $(DESTDIR)$(LIBDIR)/libjm.so $(DESTDIR)$(LIBDIR)/libjm.a \
	  $(DESTDIR)$(INCLUDEDIR)/jmInclude.h $(DESTDIR)$(INCLUDEDIR)/hirdls.h \
	  $(DESTDIR)$(INCLUDEDIR)/jmShaper.h $(DESTDIR)$(INCLUDEDIR)/jmOnline.h \
	  $(DESTDIR)$(INCLUDEDIR)/jmLimited.h \
	  $(DESTDIR)$(LIBDIR)/pkgconfig/jm.pc

WHEELS := $(REL)/wheels

wheel:
	mkdir -p $(WHEELS)
	rm -f $(WHEELS)/jm_trajectories-*.whl
	$(PYTHON) -m pip wheel --no-deps -v ./python -w $(WHEELS)
	@ls $(WHEELS)/jm_trajectories-$(PYVERSION)-cp39-abi3-*.whl

clean:
	$(CARGO) clean --target-dir $(TARGET_DIR)
