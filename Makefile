# The two quick-start commands and their parts. Every target installs what it needs first.
BUILD ?= build
JOBS ?= 2

.PHONY: deps configure build build-app run case-paper test bench format clean

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	cmake --build $(BUILD) -j $(JOBS)

build-app: configure
	cmake --build $(BUILD) -j $(JOBS) --target rockdem

# Main job: calibrate the paper's sandstone (the built-in default case) and show the table.
run: build-app
	bash cases/sandstone/calibrate.sh $(BUILD)/rockdem results/sandstone $(JOBS)

# The sandstone with the paper's own micro-parameters through UCS and Brazilian.
case-paper: build-app
	bash cases/sandstone/run.sh $(BUILD)/rockdem results/sandstone-paper

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build-app
	$(BUILD)/rockdem bench --threads 1
	$(BUILD)/rockdem bench --threads 2

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) results
