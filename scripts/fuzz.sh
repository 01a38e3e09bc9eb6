#!/usr/bin/env bash
# Runs one libFuzzer harness of fuzz/ for a given time: scripts/fuzz.sh NAME SECONDS [libFuzzer flags]
#   NAME: scene (YAML + expressions + --set), run_reader (model.json, CSVs, summary.json) or mesh.
# Builds build-fuzz/ with clang (-DGIMBAL_FUZZ=ON: ASan + UBSan + coverage), starts from the
# committed seeds in fuzz/corpus/NAME/ and keeps what it finds in build-fuzz/corpus/NAME/ (not
# committed). A crash, sanitizer report, hang (-timeout, 2 s) or leak stops it and leaves the
# input in build-fuzz/findings/NAME/; minimize it (-minimize_crash=1) and add it as a test.
# Runs niced, one job: the machine is shared.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
name="${1:?usage: scripts/fuzz.sh scene|run_reader|mesh SECONDS [libFuzzer flags]}"
seconds="${2:?usage: scripts/fuzz.sh NAME SECONDS}"
shift 2
case "$name" in scene|run_reader|mesh) ;; *) echo "fuzz.sh: unknown harness '$name'" >&2; exit 2 ;; esac

# clang and its runtime libraries (libFuzzer, ASan, UBSan) from Debian, when missing
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  SUDO=""; [ "$(id -u)" != 0 ] && SUDO=sudo
  $SUDO apt-get update -qq && $SUDO apt-get install -y -qq --no-install-recommends clang libclang-rt-dev
fi
bash "$root/scripts/install-deps.sh"

build="$root/build-fuzz"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGIMBAL_FUZZ=ON \
  -DGIMBAL_BUILD_TESTS=OFF -DGIMBAL_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
nice cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target "fuzz_$name"

mkdir -p "$build/corpus/$name" "$build/findings/$name"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:allocator_may_return_null=1"
# the sanitizers' options and cmake/lsan.supp are compiled in (cmake/GimbalSanitize.cmake)
cd "$build/findings/$name"
exec nice -n 19 "$build/fuzz_$name" -max_total_time="$seconds" -timeout=2 -rss_limit_mb=2048 -max_len=65536 \
  -print_final_stats=1 -artifact_prefix="$build/findings/$name/" "$@" "$build/corpus/$name" "$root/fuzz/corpus/$name"
