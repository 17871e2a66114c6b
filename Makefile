# The suite's commands. ROS 1 comes from Debian under /usr; /usr/bin goes first on PATH so that
# catkin runs with the interpreter that has catkin_pkg (a python3 elsewhere on PATH does not).
SHELL := /bin/bash
export PATH := /usr/bin:$(PATH)
JOBS ?= 2
BUILD_TYPE ?= Release

.PHONY: deps build test lint bench fuzz demo clean

deps:
	scripts/install-deps

build:
	scripts/build

test: deps
	scripts/run-tests

lint:
	scripts/lint

bench: deps
	scripts/build
	scripts/bench

fuzz: deps
	scripts/fuzz

# The paper's experiments on the simulator, headless, results in results/demo/ (RVIZ=1: rviz live).
demo:
	scripts/demo

clean:
	rm -rf build devel install
