#!/usr/bin/env bash
# Builds the npm package into pkg/, ready for `npm pack`:
#   1. wasm-pack build --release --target web   (glue gyrowave.js + gyrowave_bg.wasm)
#   2. npm binaryen's wasm-opt -O3               (never Debian's, toolchain.md pitfall 2)
#   3. pkg-template/ (entries, types, CLI, README) + licences, package.json merged
# Prints the .wasm size raw and gzipped. Needs `bash scripts/setup.sh` first.
# Usage: scripts/build-pkg.sh [--no-opt] [--no-simd]
#   The package is built with wasm SIMD (-C target-feature=+simd128), which every current
#   engine has: Node ≥ 16.4, Chrome/Edge 91, Firefox 89, Safari 16.4. It is 1.5x faster
#   (measured: README, Performance). --no-simd builds the scalar module instead, for older
#   engines (pkg-nosimd/ is not produced: the flag replaces pkg/).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
log() { printf '[build-pkg] %s\n' "$*" >&2; }

opt=1
simd=1
for a in "$@"; do
  case "$a" in
    --no-opt) opt=0 ;;
    --simd) simd=1 ;;
    --no-simd) simd=0 ;;
    *) echo "build-pkg.sh: unknown option '$a' (valid: --no-opt, --no-simd)" >&2; exit 2 ;;
  esac
done

wasm_opt=.tools/node_modules/.bin/wasm-opt
if [ "$opt" = 1 ] && [ ! -x "$wasm_opt" ]; then
  echo "build-pkg.sh: $wasm_opt is missing; run 'bash scripts/setup.sh' first" >&2
  exit 1
fi

out=target/wasm-pack
features=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
  --enable-mutable-globals --enable-reference-types --enable-multivalue)
if [ "$simd" = 1 ]; then
  # A separate target dir: changing RUSTFLAGS would otherwise rebuild everything each time.
  export RUSTFLAGS="${RUSTFLAGS:-} -C target-feature=+simd128"
  export CARGO_TARGET_DIR=target/wasm-simd
  out=target/wasm-simd/wasm-pack
  features+=(--enable-simd)
fi
log "wasm-pack build --release --target web$([ "$simd" = 1 ] && echo ' (simd128)')"
# wasm-opt is off in Cargo.toml's wasm-pack metadata: we run npm's binaryen ourselves below.
wasm-pack --log-level warn build --release --target web --out-dir "$(pwd)/$out" --out-name gyrowave \
  --no-pack . >&2

raw="$out/gyrowave_bg.wasm"
if [ "$opt" = 1 ]; then
  log "wasm-opt -O3 ($("$wasm_opt" --version))"
  "$wasm_opt" -O3 "${features[@]}" "$raw" -o "$out/gyrowave_bg.opt.wasm"
  raw="$out/gyrowave_bg.opt.wasm"
fi

log "assembling pkg/"
rm -rf pkg
mkdir -p pkg
cp -R pkg-template/. pkg/
cp "$out/gyrowave.js" pkg/gyrowave.js
cp "$out/gyrowave.d.ts" pkg/gyrowave.d.ts
cp "$raw" pkg/gyrowave_bg.wasm
cp LICENSE-MIT LICENSE-APACHE pkg/
version=$(awk -F'"' '/^version = /{print $2; exit}' Cargo.toml)
node scripts/merge-package-json.mjs pkg-template/package.json "$version" >pkg/package.json
chmod +x pkg/bin/gyrowave.js

size=$(wc -c <pkg/gyrowave_bg.wasm)
gz=$(gzip -9c pkg/gyrowave_bg.wasm | wc -c)
log "pkg/ ready: gyrowave $version, gyrowave_bg.wasm $size bytes raw, $gz bytes gzipped (-9)"
echo "wasm_bytes=$size wasm_gzip_bytes=$gz"
