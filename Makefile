# gyrowave: the targets the README names. Every target installs what it needs (make setup).
SHELL := /bin/bash
export PATH := $(HOME)/.cargo/bin:$(CURDIR)/.tools/node_modules/.bin:$(PATH)

.PHONY: setup demo test test-native test-wasm test-node test-e2e test-fuzz lint bench bench-criterion pkg www serve

## Install the toolchain pieces (Rust wasm target, wasm-pack, wasm-bindgen-cli, npm tools, Chromium,
## cargo-fuzz). Idempotent.
setup:
	bash scripts/setup.sh fuzz

## The main job on an embedded default: synthesize a gyro log with known noise, fit, denoise, report.
demo:
	cargo run --release --quiet --example demo

## Every test: lint, native Rust tests, the same tests as wasm in Node and headless Chrome,
## the packed npm package (API, errors, CLI, TypeScript types) installed as a user would,
## the web page end to end in headless Chromium, and a replay of the fuzz corpora.
test: setup lint test-native test-fuzz test-wasm test-node test-e2e

lint:
	cargo fmt --all -- --check
	cargo clippy --all-targets --release -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --release --lib --tests -- -D warnings

## Build the npm package into pkg/ (wasm-pack --release, npm's wasm-opt -O3, pkg-template/).
pkg: setup
	bash scripts/build-pkg.sh

## Replay the committed fuzz corpora once (deterministic; no random fuzzing in CI).
test-fuzz: setup
	bash scripts/test-fuzz-replay.sh

test-wasm: setup
	bash scripts/test-wasm.sh

test-node: pkg
	bash scripts/test-node.sh

## The static page: www/dist/ (index.html + assets) and the single file www/dist/gyrowave.html.
www: pkg
	bash scripts/build-www.sh

## Serve www/dist/ on http://127.0.0.1:8765/ and print the address (Ctrl-C stops it).
serve: www
	bash scripts/serve-www.sh

## The page's end-to-end tests in headless Chromium (counts the tests, fails on zero).
test-e2e: setup www
	bash scripts/test-e2e.sh

test-native:
	bash scripts/count-tests.sh native cargo test --release

## The benchmark table: denoise natively, as wasm through the npm package in Node, and with
## PyWavelets, in one run on this machine (times, Msamples/s, ratios, share of the measured
## peak, memory). The README's Performance section shows its latest output.
bench: pkg
	bash scripts/setup.sh python
	node benches/node-bench.mjs

## The criterion benchmarks of the kernels (benches/pipeline.rs) and benches/compare.py.
bench-criterion:
	bash scripts/setup.sh python
	cargo bench --bench pipeline
	.venv/bin/python benches/compare.py
