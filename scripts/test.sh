#!/usr/bin/env bash
# Second command of the README (and what .ci/run calls): installs what is missing, builds,
# runs the whole test suite, then builds the unit and conformance tests with AddressSanitizer
# and UBSan and runs them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j2)
# Sanitizer build: unit + conformance tests (the MPI runtime's own leaks are suppressed,
# tests/lsan.supp; deps.md pitfall 8).
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOLIBRI_SANITIZE=ON -DCOLIBRI_BENCH=OFF \
  > build-asan-configure.log 2>&1 || { cat build-asan-configure.log; exit 1; }
targets=$(cd tests && ls unit_*.cpp conformance_*.cpp | sed 's/\.cpp$//')
cmake --build build-asan -j2 --target $targets
(cd build-asan && ctest --output-on-failure -L 'unit|conformance')
echo "all tests passed"
