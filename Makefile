# SPDX-License-Identifier: Apache-2.0
# SSR-ZSON entry points. Every target installs what it needs first (scripts/install-deps.sh).
.PHONY: deps deps-dev build demo test test-asan fuzz bench package package-test wheel arm64-test arm64-bench figures format clean

JOBS ?= $(shell nproc)
# Lets ccache reuse objects across clones in different folders (CI builds a fresh clone).
export CCACHE_BASEDIR := $(CURDIR)
DEMO_OUT ?= demo-out

deps:
	@bash scripts/install-deps.sh

deps-dev:
	@bash scripts/install-deps.sh --dev

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

# Runs one real episode on the built-in demo house and writes a top-down picture.
demo: build
	./build/release/ssrzson demo --out $(DEMO_OUT)

test: build
	ctest --preset release

# Suites labelled ros, ros2, python, browser, arm64, install, docs or slurm test adapters,
# packaging, the docs' commands and the batch system, not memory safety: they run once, in `make test`.
test-asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -LE '^(ros|ros2|python|browser|arm64|install|docs|slurm)$$'

# One .deb per part in build/release (CPack DEB components, cmake/SsrPackage.cmake):
# libssrzson-planner-dev, libssrzson-sim-dev, ssrzson, ssrzson-ros, ssrzson-ros2, python3-ssrzson.
package: build
	cmake --build --preset release --target package

# Installs each .deb with dpkg -i, uses it, removes it with dpkg -r (scripts/check-deb.sh).
package-test: package
	bash scripts/check-deb.sh

# build/release/dist/ssrzson-<version>-<tags>.whl, built with Debian's python3-build (docs/python.md).
wheel: build
	bash scripts/build-wheel.sh build/release build/release/dist

# The planner stack cross-compiled for arm64 (Debian multiarch, cmake/aarch64-linux-gnu.cmake),
# its tests run under qemu-aarch64. Registers the arm64 architecture with dpkg (install-deps.sh).
arm64-test:
	@bash scripts/install-deps.sh --arm64
	cmake --preset arm64
	cmake --build --preset arm64 -j $(JOBS)
	ctest --preset arm64

# planner_bench under qemu: a functional check of the arm64 build, not a timing claim.
arm64-bench: arm64-test
	qemu-aarch64 build/arm64/bench/planner_bench

# libFuzzer targets (docs/hardening.md), built with clang in build/fuzz; each runs FUZZ_SECONDS.
FUZZ_SECONDS ?= 60
fuzz: deps-dev
	cmake --preset fuzz
	cmake --build --preset fuzz -j $(JOBS)
	bash scripts/run-fuzz.sh $(FUZZ_SECONDS)

# Regenerates the README's pictures in docs/img/ (floor plan, topdown, planner figure, GIF, plots).
figures: build
	bash scripts/make-figures.sh build/release/ssrzson docs/img

bench: build
	@for b in build/release/bench/*_bench; do echo "== $$b"; $$b --benchmark_min_time=0.2; done

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build $(DEMO_OUT)
