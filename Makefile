# coral — the README's commands. Every target runs scripts/setup first (a no-op when nothing is missing).
BUILD ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all setup configure build test demo bench format clean robot-arm64 test-arm64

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
	@python3 tools/check_format.py . --fix

clean:
	rm -rf $(BUILD) $(ARM64_BUILD)

# make robot-arm64: the robot's process cross-built for a Raspberry Pi (aarch64) in build-arm64/
# (cmake/aarch64-linux-gnu.cmake, CORAL_ROBOT_ONLY: coral-robot and the unit tests of its modules)
# and its Debian package, build-arm64/package/coral-robot_VERSION_arm64.deb. scripts/setup arm64
# installs the cross compilers, qemu and the arm64 libraries first.
# make test-arm64: those unit tests under qemu-aarch64-static, then apps/robot_arm64_test.py: the
# binary and its package, and missions whose arm64 robot processes (under qemu) join this
# machine's main container over a real Mosquitto.
ARM64_BUILD ?= build-arm64
robot-arm64:
	@scripts/setup arm64
	@cmake -S . -B $(ARM64_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCORAL_ROBOT_ONLY=ON \
		-DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/cmake/aarch64-linux-gnu.cmake >/dev/null
	@cmake --build $(ARM64_BUILD) -j $(JOBS)
	@scripts/robot-package $(ARM64_BUILD) $(ARM64_BUILD)/package

test-arm64: robot-arm64 build
	@ctest --test-dir $(ARM64_BUILD) --output-on-failure -j $(JOBS)
	@python3 apps/robot_arm64_test.py $(BUILD)/coral $(ARM64_BUILD)

# make test-sanitize: the whole suite, C++ and Python, under ASan+UBSan (build-asan/), then every
# test labelled "concurrent" (CMakeLists.txt: core::WorkerPool, the MPE batch on two threads, the
# platform, net, transport with a private Mosquitto, the robots' and fleet's missions, the CLI
# tests that run them, Python's vector_env(threads=2); not TSAN_EXCLUDE, below) under
# ThreadSanitizer (build-tsan/). Both parts always run and report; the target fails if either
# does. Each part alone: test-asan, test-tsan. The Python suites load the sanitizer's runtime
# first (python/CMakeLists.txt).
# LeakSanitizer and ThreadSanitizer suppressions name the library and why (tools/*.supp).
SANITIZE_BUILD_TYPE ?= RelWithDebInfo
# -O1 -g1 (line tables: every report still names file and line) compiles in less than half the
# time of RelWithDebInfo's -O2 -g (mpe_command.cc under ASan: 41 s against 92 s), which puts the
# whole target within the hour on two cores; -O1 is what the sanitizers' documentation advises.
SANITIZE_FLAGS ?= -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
ASAN_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan.supp
# The learning tests of the PPO trainers (names with "Learns": how well a CI-sized run learns)
# run under ASan, not TSan: their threads are the WorkerPool's, which TSan checks in the
# trainers' thread-count tests (TheSameSeedGivesTheSameRunWhateverTheThreadCount) in a fraction
# of their ten minutes there.
TSAN_EXCLUDE = Learns
TSAN_ENV = TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/tools/tsan.supp

.PHONY: test-sanitize test-asan test-tsan
test-sanitize: setup
	@asan=passed; tsan=passed; \
	$(MAKE) --no-print-directory test-asan || asan=FAILED; \
	$(MAKE) --no-print-directory test-tsan || tsan=FAILED; \
	echo "test-sanitize: ASan+UBSan $$asan, TSan $$tsan"; \
	[ $$asan = passed ] && [ $$tsan = passed ]

test-asan: setup
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=$(SANITIZE_BUILD_TYPE) $(SANITIZE_FLAGS) -DCORAL_SANITIZE=ON $(CMAKE_FLAGS) >/dev/null
	@cmake --build build-asan -j $(JOBS)
	@$(ASAN_ENV) ctest --test-dir build-asan --output-on-failure -j $(JOBS)

test-tsan: setup
	@cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=$(SANITIZE_BUILD_TYPE) $(SANITIZE_FLAGS) -DCORAL_TSAN=ON $(CMAKE_FLAGS) >/dev/null
	@cmake --build build-tsan -j $(JOBS) --target concurrent_tests
	@$(TSAN_ENV) ctest --test-dir build-tsan -L concurrent -E '$(TSAN_EXCLUDE)' --output-on-failure -j $(JOBS)
