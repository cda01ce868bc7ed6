# The two commands a new user needs: `make demo` and `make test`. Both install what is
# missing (Debian packages), configure a Release build and build it first.
BUILD ?= build
JOBS  ?= 2
ASAN_BUILD   ?= build-asan
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 60

.PHONY: all deps configure build test demo bench compare figures clean sanitize fuzz

all: build

# Runs on every make: one dpkg-query (~20 ms); apt-get only when a package is missing.
deps:
	@tools/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

demo: build
	$(BUILD)/heptaplan plan examples/paper_case_1.yaml -o out/paper_case_1

# The README's pictures, drawn by heptaplan itself from the bundled paper case 1.
figures: build
	$(BUILD)/heptaplan plan examples/paper_case_1.yaml -o out/figures -q
	$(BUILD)/heptaplan report examples/paper_case_1.yaml out/figures/result.json --png
	mkdir -p docs/images && cp out/figures/motion.png out/figures/joints.png docs/images/

bench: build
	$(BUILD)/bench/heptaplan_bench
	python3 bench/process_start.py --cli $(BUILD)/heptaplan  # the CLI as a whole process
	PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/python_threads.py  # plans in two Python threads

compare: build  # every mode on every bundled scene, 100 seeds, one thread (a few minutes)
	$(BUILD)/bench/heptaplan_compare --seeds 100 --markdown docs/benchmarks.md

# The suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer (any report
# fails the test), -O1 with line tables and assertions on; the benchmarks and the OMPL
# comparison (bench/, not the library), the Python module and what the sanitizers cannot watch
# are left out to keep CI short; docs/reliability.md, "Sanitizers".
sanitize: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
	  -DHEPTAPLAN_SANITIZE=ON -DHEPTAPLAN_BUILD_BENCH=OFF -DHEPTAPLAN_BUILD_OMPL_BASELINE=OFF
	cmake --build $(ASAN_BUILD) -j$(JOBS)
	ctest --test-dir $(ASAN_BUILD) --output-on-failure -j$(JOBS)

# Each libFuzzer target (clang, with ASan and UBSan) for FUZZ_SECONDS from its seed corpus and
# regressions; inputs it finds go to $(FUZZ_BUILD)/corpus, a crash or hang to
# $(FUZZ_BUILD)/artifacts (then add it to tests/fuzz/regressions); docs/reliability.md.
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DHEPTAPLAN_FUZZ=ON -DHEPTAPLAN_BUILD_TESTS=OFF \
	  -DHEPTAPLAN_BUILD_BENCH=OFF -DHEPTAPLAN_BUILD_EXAMPLES=OFF -DHEPTAPLAN_BUILD_OMPL_BASELINE=OFF
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzz_scene fuzz_result
	@echo "fuzz_scene and fuzz_result side by side, $(FUZZ_SECONDS) s each (logs: $(FUZZ_BUILD)/fuzz_*.log)"
	@for t in scene result; do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/artifacts; \
	  timeout=10; [ $$t = result ] && timeout=60; \
	  { $(FUZZ_BUILD)/tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=$$timeout -rss_limit_mb=2048 \
	      -dict=tests/fuzz/$$t.dict -artifact_prefix=$(FUZZ_BUILD)/artifacts/ -print_final_stats=1 \
	      $(FUZZ_BUILD)/corpus/$$t tests/fuzz/corpus/$$t tests/fuzz/regressions/$$t \
	      > $(FUZZ_BUILD)/fuzz_$$t.log 2>&1; echo $$? > $(FUZZ_BUILD)/fuzz_$$t.status; } & \
	done; wait
	@failed=0; for t in scene result; do \
	  if [ "$$(cat $(FUZZ_BUILD)/fuzz_$$t.status)" != 0 ]; then tail -n 60 $(FUZZ_BUILD)/fuzz_$$t.log; failed=1; fi; \
	  echo "fuzz_$$t:" $$(grep -E '^stat::(number_of_executed_units|new_units_added|peak_rss_mb)' $(FUZZ_BUILD)/fuzz_$$t.log); \
	done; exit $$failed

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) out
