# The two commands a new user needs: `make demo` and `make test`. Both install what is
# missing (Debian packages), configure a Release build and build it first.
BUILD ?= build
JOBS  ?= 2

.PHONY: all deps configure build test demo bench compare figures clean

all: build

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

compare: build  # every mode on every bundled scene, 100 seeds, one thread (a few minutes)
	$(BUILD)/bench/heptaplan_compare --seeds 100 --markdown docs/benchmarks.md

clean:
	rm -rf $(BUILD) out
