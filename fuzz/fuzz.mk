# fuzz.mk: libFuzzer harnesses (clang -fsanitize=fuzzer,address,undefined),
# called by the Makefile's `fuzz` (FUZZ_SECONDS=60) and `fuzz-short` (10 s)
# targets:  make -f fuzz/fuzz.mk FUZZ_SECONDS=N run
# The harnesses link the library of clang's sanitizer build
# (build/san-clang/libbike.a, made by `make fuzz-lib`: the one of `make
# sanitize`, whose clang flags carry the coverage instrumentation
# libFuzzer follows), not the gcc libbike.a.  A harness is built only
# when the loader it tests exists.  Seeds come from the real input files;
# the corpus grows in build/fuzz/corpus-NAME.  A crash fails the run and
# leaves its input in build/fuzz/crash-NAME-*: fix it, then add it to
# tests/bad/ with a MANIFEST line.
CLANG        ?= clang
FUZZ_SECONDS ?= 60
# One input's time bound: a hang, not a slow input, is what it catches.
# The serve harness's search requests make their winner as the page does
# (verified, its handling), which under the sanitizers and a machine
# running the other harnesses beside it took over 10 s once.
FUZZ_TIMEOUT ?= 30
FB           := build/fuzz
PKGS         := nlopt lapacke openblas libcjson plplot libmicrohttpd
SAN          := -fsanitize=address,undefined -fno-sanitize-recover=all
FCFLAGS      := -std=c11 -g -O1 -fno-omit-frame-pointer $(SAN) \
                $(patsubst %,-I%,$(wildcard include/*)) \
                $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
FLIBS        := $(shell pkg-config --libs $(PKGS) 2>/dev/null) \
                $(shell pkg-config --libs sundials-arkode \
                  sundials-nvecserial 2>/dev/null || \
                  echo -lsundials_arkode -lsundials_nvecserial) -lpthread -lm

LIB := build/san-clang/libbike.a

# name: harness, needed loader source, seed files
HARNESSES := design
SEEDS_design := $(wildcard designs/*.json designs/measured/*.json \
                  tests/bad/crash_design_*.json)
ifneq ($(wildcard src/io/io_search.c),)
ifneq ($(wildcard fuzz/fuzz_config.c),)
HARNESSES += config
SEEDS_config := $(wildcard designs/searches/*.json)
endif
endif
ifneq ($(wildcard src/io/io_bp.c),)
ifneq ($(wildcard fuzz/fuzz_import.c),)
HARNESSES += import
SEEDS_import := $(wildcard tests/cli/data/*.txt tests/data/*.txt designs/imports/*.txt \
                  tests/data/bp/bicycles/*/*/*.txt)
endif
endif
ifneq ($(wildcard src/cli/serve_api.c),)
ifneq ($(wildcard fuzz/fuzz_serve.c),)
HARNESSES += serve
SEEDS_serve := $(wildcard fuzz/serve/*.req)
endif
endif
ifneq ($(wildcard src/cli/serve_head.c),)
ifneq ($(wildcard fuzz/fuzz_head.c),)
HARNESSES += head
SEEDS_head := $(wildcard fuzz/head/*.http)
endif
endif
BINS := $(patsubst %,$(FB)/fuzz_%,$(HARNESSES))

.PHONY: run build FORCE $(patsubst %,run-%,$(HARNESSES))
build: $(BINS)

# The library: the Makefile's (a no-op when it is up to date; the
# harnesses relink when it changed).
$(LIB): FORCE
	@$(MAKE) --no-print-directory -f Makefile fuzz-lib
FORCE:

$(FB)/fuzz_%: fuzz/fuzz_%.c $(LIB)
	@mkdir -p $(@D)
	$(CLANG) $(FCFLAGS) -fsanitize=fuzzer -o $@ $< $(LIB) $(FLIBS)

# Runs each harness for FUZZ_SECONDS (run-NAME: one of them; make -jN runs
# N at a time); prints its executions; fails on a crash (libFuzzer exits
# non-zero and writes the input).
run: $(patsubst %,run-%,$(HARNESSES))

$(patsubst %,run-%,$(HARNESSES)): run-%: $(FB)/fuzz_%
	@h=$*; c=$(FB)/corpus-$$h; s=$(FB)/seed-$$h; mkdir -p $$c; \
	  rm -rf $$s; mkdir -p $$s; \
	  for f in $(SEEDS_$*); do cp $$f $$s/; done; \
	  dict=; [ -f fuzz/$$h.dict ] && dict=-dict=fuzz/$$h.dict; \
	  echo "== fuzz $$h: $(FUZZ_SECONDS) s"; \
	  if ! $(FB)/fuzz_$$h -max_total_time=$(FUZZ_SECONDS) \
	       -print_final_stats=1 -timeout=$(FUZZ_TIMEOUT) -rss_limit_mb=2048 \
	       -artifact_prefix=$(FB)/crash-$$h- $$dict $$c $$s \
	       > $(FB)/fuzz-$$h.log 2>&1; then \
	    tail -n 40 $(FB)/fuzz-$$h.log; \
	    echo "fuzz $$h: CRASH (input in $(FB)/crash-$$h-*)"; exit 1; \
	  fi; \
	  n=$$(sed -n 's/^stat::number_of_executed_units: *//p' \
	       $(FB)/fuzz-$$h.log | tail -n 1); \
	  [ -n "$$n" ] || n=$$(sed -n 's/^#\([0-9]*\).*DONE.*/\1/p' \
	       $(FB)/fuzz-$$h.log | tail -n 1); \
	  echo "fuzz $$h: $$n executions in $(FUZZ_SECONDS) s, no crash"
