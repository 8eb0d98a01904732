#!/usr/bin/env bash
# Builds rh1bench, runs every unit/end-to-end test (ctest) and every scenario under
# scenarios/ (each in its own process, so one crash cannot hide the others' results).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 900

# every scenario, each in its own process (rh1bench suite), judged and compared with the
# committed baseline; JUnit for the CI's test reporter, reports and telemetry beside it, and
# for whatever fails its video and plots, all linked from index.html
out=build/scenario-results
mkdir -p "$out"
code=0
build/app/rh1bench suite scenarios --junit "$out/junit.xml" --out "$out" \
  --html "$out/index.html" --baseline scenarios/baseline.json | tee "$out/suite.txt" || code=$?

# the suite's last line: "suite: N scenarios: N ok, N failed (...)"
summary=$(grep -E '^suite[^:]*: [0-9]+ scenarios: ' "$out/suite.txt" | tail -n 1 || true)
passed=$(sed -nE 's/^suite[^:]*: [0-9]+ scenarios: ([0-9]+) ok, ([0-9]+) failed.*/\1/p' <<<"$summary")
failed=$(sed -nE 's/^suite[^:]*: [0-9]+ scenarios: ([0-9]+) ok, ([0-9]+) failed.*/\2/p' <<<"$summary")
if [ -z "$passed" ]; then  # the suite stopped before judging anything (bad input)
  passed=0
  failed=$(find scenarios -name '*.xml' | wc -l)
fi
echo "scenarios: $passed passed, $failed failed"
[ "$code" -eq 0 ] && [ "$failed" -eq 0 ]
