#!/usr/bin/env bash
# Builds the libFuzzer targets with clang under ASan+UBSan and runs one of them.
# Usage: scripts/fuzz.sh [TARGET] [RUNS]    default: sexp_fuzz 1000000
# Targets: sexp_fuzz, server_command_fuzz, sensor_scanner_fuzz (see/sense_body scanners against the generic reader).
# The corpus starts from the real server datagrams in tests/data and grows in fuzz-corpus/TARGET.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:-sexp_fuzz}
runs=${2:-1000000}

"$root/scripts/setup.sh" --no-build
need=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  [ "$(id -u)" -eq 0 ] || { echo "fuzz.sh: needs root to install ${need[*]}" >&2; exit 1; }
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

build="$root/build-fuzz"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPASSGRAD_FUZZ=ON -DPASSGRAD_BUILD_TESTS=OFF > "$root/build-fuzz.configure.log" 2>&1 \
  || { cat "$root/build-fuzz.configure.log" >&2; exit 1; }
cmake --build "$build" --target "$target" -j "$(nproc)"

corpus="$root/fuzz-corpus/$target"
mkdir -p "$corpus"
if [ -z "$(ls -A "$corpus")" ]; then
  # Seed with real traffic: every datagram of the captured session, one file each.
  log="$root/tests/data/rcssserver-19/session-v19.log"
  i=0
  { grep -E '^recv[0-9]? ' "$log" | cut -d' ' -f3-; grep -E '^send[0-9@]*[0-9]* ' "$log" | cut -d' ' -f2-; } |
    while IFS= read -r line; do printf '%s' "$line" > "$corpus/seed-$i"; i=$((i + 1)); done
  if [ "$target" = sensor_scanner_fuzz ]; then
    # The differential scanner target: also every see and sense_body of the other real-server traces.
    i=0
    for log in "$root/tests/data/rcssserver-19/see-samples.log" "$root/tests/data/rcssserver-19/physics-noise-off-raw.log"; do
      grep -oE '\((see|sense_body) .*' "$log" | sed 's/\\n$//' |
        while IFS= read -r line; do printf '%s' "$line" > "$corpus/sensor-$(basename "$log" .log)-$i"; i=$((i + 1)); done
    done
  fi
fi
"$build/bin/$target" -runs="$runs" -max_len=8192 -print_final_stats=1 "$corpus"
