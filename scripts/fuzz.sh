#!/usr/bin/env bash
# A long fuzz campaign over every reader of user input (crates/ringlab-cli/tests/fuzz_inputs.rs):
#   bash scripts/fuzz.sh [INPUTS_PER_TARGET]     (default 200000; about 1-3 min per target)
# Stable Rust, no extra tools; the test run in CI uses 400 inputs per target.
set -euo pipefail
cd "$(dirname "$0")/.."
export RINGLAB_FUZZ_ITERS="${1:-200000}"
cargo test --release -p ringlab-cli --test fuzz_inputs -- --test-threads 2 --nocapture
