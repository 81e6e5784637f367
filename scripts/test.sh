#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite: once in Release, once under
# AddressSanitizer + UndefinedBehaviorSanitizer, then the shipped regression scenarios with
# their shipped parameters (Release), recorded as JUnit XML and an HTML report in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release
ctest --test-dir build --output-on-failure -j "$(nproc)"
build/src/app/stemsim regress machines --out build/regress-out --jobs "$(nproc)" \
  --junit build/regress-junit.xml --report build/regress-report.html
bash scripts/build.sh asan
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" --timeout 1500
