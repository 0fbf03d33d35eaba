# Optional shorthand; every recipe is a one-line wrapper of a command the README spells out.

# Run every check and write reports/ (the main job).
verify:
    cargo run --release -- verify

# Run the test suite.
test:
    cargo test --workspace --release

# Compare with the committed baseline (what CI gates on).
check:
    cargo run --release -- verify --check

# Accept the current results as the new baseline.
bless:
    cargo run --release -- verify --bless

# Run the benchmarks (criterion).
bench:
    cargo bench --workspace

# All CI checks.
ci:
    bash .ci/run
