#!/usr/bin/env bash
# Fuzz the case reader with libFuzzer (doc/fuzzing.md): configure build-fuzz with clang++
# (AddressSanitizer + UndefinedBehaviorSanitizer), build only the harness, and run it for a
# fixed time on the bundled cases as seeds. Exits non-zero if the fuzzer finds a crash, a leak
# or a hang; the input that did it is left in build-fuzz/fuzz/artifacts/.
#   bash scripts/fuzz.sh [seconds (default 60)] [more libFuzzer options...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
dir=build-fuzz
CXX=clang++ cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYGEAR_FUZZ=ON \
  -DHYGEAR_BUILD_TESTS=OFF > build-fuzz.cmake.log 2>&1 || { cat build-fuzz.cmake.log; exit 1; }
cmake --build "$dir" --target fuzz_case_reader -j "$(nproc)"
mkdir -p "$dir/fuzz/corpus" "$dir/fuzz/artifacts"
"$dir/bin/fuzz_case_reader" "$dir/fuzz/corpus" "$dir/fuzz/seed" \
  -dict=tests/fuzz/case_keys.dict -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$dir/fuzz/artifacts/" -print_final_stats=1 "$@"
