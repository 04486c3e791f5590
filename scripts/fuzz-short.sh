#!/usr/bin/env bash
# A short fuzz run for CI: each fuzz target (fuzz/fuzz_targets/) for
# FUZZ_SECONDS (default 25 s) under libFuzzer when nightly and cargo-fuzz are
# installed, starting from the committed seed corpus (copied, so CI never
# writes into fuzz/corpus). On a machine without them it replays the corpus
# plus a few thousand generated inputs through the same target functions in
# an ordinary `cargo test` on stable (fuzz/tests/replay.rs) instead; the
# replay always runs. FUZZ_SECONDS=0 runs the replay only. The first
# libFuzzer build (release, coverage-instrumented faer) takes minutes.
#
# The 10-minute runs stay out of CI:
#   cargo +nightly fuzz run g2o_reader  -- -max_total_time=600
#   cargo +nightly fuzz run solve_bytes -- -max_total_time=600
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
seconds="${FUZZ_SECONDS:-25}"
targets=(g2o_reader solve_bytes)

# The replay always runs: it is quick and needs nothing but stable Rust. It
# builds in fuzz/target (its own workspace), not in the main target dir.
cargo test --manifest-path fuzz/Cargo.toml --no-default-features --test replay

if [ "$seconds" = 0 ]; then
  echo "fuzz-short: FUZZ_SECONDS=0; ran the corpus replay only"
elif rustup run nightly rustc --version >/dev/null 2>&1 && cargo fuzz --version >/dev/null 2>&1; then
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
  for t in "${targets[@]}"; do
    mkdir -p "$work/$t"
    cp fuzz/corpus/"$t"/* "$work/$t/"
    echo "== fuzz $t for ${seconds}s"
    if ! cargo +nightly fuzz run "$t" "$work/$t" -- \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
      -print_final_stats=1 >"$work/$t.log" 2>&1; then
      tail -n 80 "$work/$t.log"
      echo "fuzz-short: $t failed; the crashing input is in fuzz/artifacts/$t/" >&2
      exit 1
    fi
    grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss" "$work/$t.log" || true
  done
else
  echo "fuzz-short: nightly or cargo-fuzz not installed; ran the corpus replay only"
fi
