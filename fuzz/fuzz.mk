# fuzz.mk: libFuzzer harnesses (clang -fsanitize=fuzzer,address,undefined),
# called by the Makefile's `fuzz` (FUZZ_SECONDS=60) and `fuzz-short` (10 s)
# targets:  make -f fuzz/fuzz.mk FUZZ_SECONDS=N run
# The library sources are compiled again with clang and the fuzzer's
# coverage instrumentation (not the gcc libbike.a).  A harness is built only
# when the loader it tests exists.  Seeds come from the real input files;
# the corpus grows in build/fuzz/corpus-NAME.  A crash fails the run and
# leaves its input in build/fuzz/crash-NAME-*: fix it, then add it to
# tests/bad/ with a MANIFEST line.
CLANG        ?= clang
FUZZ_SECONDS ?= 60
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

LIB_SRC := $(filter-out src/cli/main.c,$(wildcard src/*/*.c))
LIB_OBJ := $(patsubst src/%.c,$(FB)/%.o,$(LIB_SRC))
# The page's files, embedded as in the Makefile (serve_api.c serves them).
WEB_FILES := $(sort $(wildcard web/*.html web/*.css web/*.js web/*.svg))
ifneq ($(wildcard tools/embed.c),)
LIB_OBJ += $(FB)/gen/serve_assets.o
endif

# name: harness, needed loader source, seed files
HARNESSES := design
SEEDS_design := $(wildcard designs/*.json designs/measured/*.json)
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
BINS := $(patsubst %,$(FB)/fuzz_%,$(HARNESSES))

.PHONY: run build
.SECONDARY: $(LIB_OBJ)
build: $(BINS)

$(FB)/%.o: src/%.c $(wildcard include/*/*.h)
	@mkdir -p $(@D)
	$(CLANG) $(FCFLAGS) -fsanitize=fuzzer-no-link -c -o $@ $<

# src/cli/version.c includes the version text the Makefile generates;
# the harnesses get a fixed one.
$(FB)/gen/version.h:
	@mkdir -p $(@D)
	@printf '#define BIKE_VERSION_TEXT "bikedesign (fuzz build)"\n' > $@
$(FB)/cli/version.o: $(FB)/gen/version.h
$(FB)/cli/version.o: FCFLAGS += -I$(FB)/gen

$(FB)/tools/embed: tools/embed.c
	@mkdir -p $(@D)
	$(CLANG) -std=c11 -O1 -o $@ $<

$(FB)/gen/serve_assets.c: $(FB)/tools/embed $(WEB_FILES)
	@mkdir -p $(@D)
	$(FB)/tools/embed $@ web $(WEB_FILES)

$(FB)/gen/serve_assets.o: $(FB)/gen/serve_assets.c
	$(CLANG) $(FCFLAGS) -fsanitize=fuzzer-no-link -c -o $@ $<

$(FB)/fuzz_%: fuzz/fuzz_%.c $(LIB_OBJ)
	$(CLANG) $(FCFLAGS) -fsanitize=fuzzer -o $@ $< $(LIB_OBJ) $(FLIBS)

# Runs each harness for FUZZ_SECONDS; prints its executions; fails on a
# crash (libFuzzer exits non-zero and writes the input).
run: $(BINS)
	@set -e; for h in $(HARNESSES); do \
	  c=$(FB)/corpus-$$h; s=$(FB)/seed-$$h; mkdir -p $$c; \
	  rm -rf $$s; mkdir -p $$s; \
	  case $$h in \
	    design) seeds="$(SEEDS_design)";; \
	    config) seeds="$(SEEDS_config)";; \
	    import) seeds="$(SEEDS_import)";; \
	    serve) seeds="$(SEEDS_serve)";; \
	  esac; \
	  for f in $$seeds; do cp $$f $$s/; done; \
	  dict=; [ -f fuzz/$$h.dict ] && dict=-dict=fuzz/$$h.dict; \
	  echo "== fuzz $$h: $(FUZZ_SECONDS) s"; \
	  if ! $(FB)/fuzz_$$h -max_total_time=$(FUZZ_SECONDS) \
	       -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
	       -artifact_prefix=$(FB)/crash-$$h- $$dict $$c $$s \
	       > $(FB)/fuzz-$$h.log 2>&1; then \
	    tail -n 40 $(FB)/fuzz-$$h.log; \
	    echo "fuzz $$h: CRASH (input in $(FB)/crash-$$h-*)"; exit 1; \
	  fi; \
	  n=$$(sed -n 's/^stat::number_of_executed_units: *//p' \
	       $(FB)/fuzz-$$h.log | tail -n 1); \
	  [ -n "$$n" ] || n=$$(sed -n 's/^#\([0-9]*\).*DONE.*/\1/p' \
	       $(FB)/fuzz-$$h.log | tail -n 1); \
	  echo "fuzz $$h: $$n executions in $(FUZZ_SECONDS) s, no crash"; \
	done
