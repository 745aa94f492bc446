#!/usr/bin/env bash
# Builds the web page (web/): the library compiled to WebAssembly by Debian's emscripten,
# and the page's static files, into OUT (default build/web). Incremental: a second run
# rebuilds only what changed. Serve OUT with `node web/serve.mjs` (docs/web.md).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
out=${1:-$root/build/web}
work=${MIDAIR_WEB_BUILD:-$root/build/web-build}
command -v emcmake >/dev/null || { echo "build-web: emscripten is missing (apt-get install emscripten; scripts/setup.sh does)" >&2; exit 1; }
[ -d web/node_modules/uplot ] || { echo "build-web: web/node_modules is missing: (cd web && npm ci)" >&2; exit 1; }
# emscripten 3.1.6 runs its JS optimizer with Debian's node modules above -O0
export NODE_PATH=/usr/share/nodejs
# system headers through a folder of their own: -I/usr/include would shadow emscripten's libc
inc=$work/sysinclude
mkdir -p "$inc"
for d in boost eigen3 fmt nlohmann CLI; do ln -sfn /usr/include/$d "$inc/$d"; done
if [ ! -f "$work/build.ninja" ]; then
  emcmake cmake -S web -B "$work" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMIDAIR_SYSINCLUDE="$inc" -DMIDAIR_WEB_OUT="$out" >/dev/null
fi
cmake --build "$work" -j"$(nproc)"
