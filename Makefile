# The two quick-start commands and their parts. Every target installs what it needs first.
BUILD ?= build
JOBS ?= 2

.PHONY: deps configure build build-app run test bench format clean

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	cmake --build $(BUILD) -j $(JOBS)

build-app: configure
	cmake --build $(BUILD) -j $(JOBS) --target rockdem

# Main job: the built-in default case, the paper's sandstone through UCS and Brazilian.
run: build-app
	bash cases/sandstone/run.sh $(BUILD)/rockdem results/sandstone

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build-app
	$(BUILD)/rockdem bench --threads 1
	$(BUILD)/rockdem bench --threads 2

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) results
