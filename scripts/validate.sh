#!/usr/bin/env bash
# Writes the generated tables of docs/validation.md from fresh runs: builds seatsim and the table
# writer (Release, build/), then reruns every deck the tables read (the FE-seat samples, their
# variants in validation/, the seat-only decks of tests/data/samples) into a scratch folder and
# rewrites each table between its marker comments, leaving the prose alone. Review the change with
# `git diff docs/validation.md` and commit it with the change that moved the figures.
#
#   scripts/validate.sh [--check] [BLOCK...]
#
# --check compares instead of writing (exit 1 on a stale table), as the ctest label
# validation_figures does. VALIDATE_SCRATCH (default out/validation) is where the runs write.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=write
if [[ "${1:-}" == --check ]]; then
  mode=check
  shift
fi
scratch=${VALIDATE_SCRATCH:-out/validation}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
nice cmake --build build -j"$(nproc)" --target seatsim validation_tables >> build.log 2>&1 || { tail -50 build.log; exit 1; }
start=$SECONDS
nice build/tools/validation_tables "$mode" --seatsim build/app/seatsim --source . --scratch "$scratch" "$@"
echo "seatsim: validation tables ${mode} took $((SECONDS - start)) s (runs in $scratch)"
