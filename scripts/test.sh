#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine (as root): install the Debian packages,
# check formatting, build with warnings as errors and run ctest; then build once more with
# AddressSanitizer + UndefinedBehaviorSanitizer and run the suite again, and fuzz the case
# reader for a minute (clang + libFuzzer, scripts/fuzz.sh).
#   HYGEAR_SKIP_SANITIZERS=1 scripts/test.sh   skips the sanitizer pass and the fuzzing (local use)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

echo "== clang-format check"
mapfile -t sources < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 2>/dev/null ||
  find src tests -name '*.[ch]pp')
clang-format --dry-run --Werror "${sources[@]}"

echo "== release build (-Wall -Wextra -Werror)"
# Both builds are unity builds (CMakeLists.txt, HYGEAR_UNITY; 8 files a translation unit): they
# take about half the time; a default (non-unity) build still compiles each file on its own.
bash scripts/build.sh build -DHYGEAR_UNITY=ON
(cd build && ctest --output-on-failure -j "$(nproc)")

if [[ "${HYGEAR_SKIP_SANITIZERS:-0}" != "1" ]]; then
  echo "== ASan + UBSan build"
  # Warnings are errors in the release build; GCC 12 gives false maybe-uninitialized
  # warnings inside <regex> under the sanitizers, so this build does not use -Werror.
  generator=()
  if [[ ! -f build-asan/CMakeCache.txt ]] && command -v ninja > /dev/null; then
    generator=(-G Ninja)
  fi
  cmake -S . -B build-asan "${generator[@]}" -DCMAKE_BUILD_TYPE=Debug -DHYGEAR_SANITIZE=ON \
    -DHYGEAR_WERROR=OFF -DHYGEAR_UNITY=ON > build-asan.cmake.log 2>&1 ||
    { cat build-asan.cmake.log; exit 1; }
  cmake --build build-asan -j "$(nproc)"
  # The reduced paper studies (label "study") and the checks of the bundled 25 000-DOF ring
  # meshes (label "heavy") ran in the release pass; here they would take far longer and add no
  # coverage beyond the lighter tests of the same code paths. So do five long numerical
  # verifications (40-60 s each here, the CI's budget) whose code lighter tests run under the
  # sanitizers: the three undamped energy-drift runs (the strategies tests step the same loops),
  # the hexahedral annulus convergence (the hexahedron's own tests), the whole-overlap-ratio
  # Fourier sums, and the 100 000-body reader scaling guard (a timing guard, meaningless here).
  slow='does not drift|a solid annulus lies just above|a whole overlap ratio gives'
  slow+='|100 000 bodies and shafts are read'
  # The 3-D rim's system-level checks (15-25 s each here) repeat, on an 84 000-DOF-class path
  # the lighter 3-D contact, VTK and error tests already run under the sanitizers.
  slow+='|a very stiff 3-D rim reproduces|strategies agree on a 3-D rim'
  slow+='|with a fixed outer surface|share equally on a 3-D rim'
  # The housing script (Python, 25 s) regenerates the bundled superelement: no C++ to check.
  slow+='|the housing script regenerates'
  # The run-up (140 000 steps, 3 s here, a minute or more there) steps the transient loop the
  # ramp's unit and error tests, the quasi-static and the transient tests run under them.
  slow+='|a run-up through a Campbell crossing'
  # The sweep's stop tests (100-200 s each here) wait out points long enough for a signal to
  # land mid-sweep, some under mpirun; the other sweep tests run the same code under them.
  slow+='|SIGTERM and SIGHUP stop a sweep|SIGTERM to a worker rank alone'
  slow+='|SIGTERM to mpirun stops a sweep|SIGTERM to rank 0 stops a sweep'
  # The np = 1 and 2 equality of the FE-ring transient, statics and modes (10 runs, 40 s here):
  # the shared solves' code runs under the sanitizers in the np = 2 error and signal tests.
  slow+='|statics and modes are the serial solvers'
  # Its signal test (100 s here: it waits for rows of a slow sanitized run) ran in the release
  # pass; the serving ranks' loop runs here in the np = 2 error test.
  slow+='|SIGTERM to a run whose solves are shared'
  # OpenMPI's start-up allocations (PETSc backend) are suppressed by name: tests/lsan.supp
  # (the tests that start MPI use the slow unwinder, tests/CMakeLists.txt).
  lsan_supp="$PWD/tests/lsan.supp"
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$lsan_supp:print_suppressions=0" \
    ctest --output-on-failure -j "$(nproc)" -LE "study|heavy" -E "$slow")

  echo "== libFuzzer on the case reader, 60 s (doc/fuzzing.md)"
  bash scripts/fuzz.sh 60
fi
