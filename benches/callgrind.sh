#!/usr/bin/env bash
# Instructions per call of the per-step path, counted by valgrind's callgrind: stable numbers
# on a noisy machine where wall-clock times are not. Builds the release example
# crates/hexapose/examples/solve_loop.rs, runs each kind with N calls and with 0 under
# callgrind, and prints (Ir(N) - Ir(0)) / N.
#
#   benches/callgrind.sh            # N = 2000
#   N=10000 benches/callgrind.sh
#   benches/callgrind.sh --markdown # the table as markdown (docs/performance.md)
set -euo pipefail

cd "$(dirname "$0")/.."
N=${N:-2000}
markdown=false
[[ ${1:-} == --markdown ]] && markdown=true

command -v valgrind >/dev/null || { echo "callgrind.sh: valgrind is not installed" >&2; exit 1; }
cargo build --release -q -p hexapose --example solve_loop
target_dir=$(cargo metadata --format-version 1 --no-deps | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')
bin="$target_dir/release/examples/solve_loop"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# total instructions (Ir) of one run of `solve_loop kind n`
instructions() {
    valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" "$bin" "$1" "$2" 2>"$out/log" \
        || { cat "$out/log" >&2; exit 1; }
    sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out/cg.out"
}

if $markdown; then
    echo "| call | instructions per call |"
    echo "| --- | ---: |"
else
    printf '%-34s %14s\n' "call (N = $N)" "instructions"
fi
while read -r kind label; do
    base=$(instructions "$kind" 0)
    full=$(instructions "$kind" "$N")
    per=$(( (full - base + N / 2) / N ))
    if $markdown; then
        echo "| $label | $per |"
    else
        printf '%-34s %14d\n' "$label" "$per"
    fi
done <<'EOF'
none Robot::solve, 6 legs, none
paper Robot::solve, 6 legs, paper
holonomic Robot::solve, 6 legs, holonomic
rolling RollingState::step, 6 legs
inverse Leg::inverse
path_at PosePath::at
controller Controller::step, 6 legs, rolling
EOF
