#!/usr/bin/env bash
# Configures a build folder: tools/configure.sh BUILD_DIR [cmake arguments...]. A new folder gets the
# Ninja generator (it keeps both cores busy across targets, where make waits for each library to be
# archived before compiling the next one's sources); a folder configured before keeps its generator.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: tools/configure.sh BUILD_DIR [cmake arguments...]" >&2; exit 2; }
dir="$1"
shift
generator=()
if [ ! -f "$dir/CMakeCache.txt" ] && command -v ninja > /dev/null; then generator=(-G Ninja); fi
cmake -S "$root" -B "$dir" "${generator[@]}" "$@"
