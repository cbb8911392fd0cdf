# coral — the README's commands. Every target runs scripts/setup first (a no-op when nothing is missing).
BUILD ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all setup configure build test demo bench format clean

all: build

setup:
	@scripts/setup

$(BUILD)/build.ninja: CMakeLists.txt
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS) >/dev/null

configure: setup $(BUILD)/build.ninja

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

demo: build
	@scripts/demo $(BUILD)/coral

bench: build
	@bench/run $(BUILD)

format:
	@find . -path ./$(BUILD) -prune -o \( -name '*.h' -o -name '*.cc' \) -print | xargs clang-format -i

clean:
	rm -rf $(BUILD)
