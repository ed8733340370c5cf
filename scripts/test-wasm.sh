#!/usr/bin/env bash
# Runs the native integration tests (tests/*.rs) compiled to wasm32, in two worlds:
#   node    wasm-bindgen-test-runner in Node
#   chrome  the same binaries in headless Debian Chromium through chromedriver
#   simd    the tests built with wasm SIMD (+simd128, the npm package's build) in Node
# Browser tests are skipped silently when something is off (toolchain.md pitfall 7), so this
# script counts the "test result:" lines of each world and fails if a world ran no test or
# any test failed. --release: the golden-vector sweeps are slow in a wasm debug build.
# Usage: scripts/test-wasm.sh [node|chrome]...   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner

worlds=("$@")
[ ${#worlds[@]} -eq 0 ] && worlds=(node chrome simd)
logdir=target/test-wasm
mkdir -p "$logdir"
status=0
summary=()

for world in "${worlds[@]}"; do
  log="$logdir/$world.log"
  case "$world" in
    node) env_args=() ;;
    simd)
      # Its own target dir: other RUSTFLAGS would rebuild the scalar tests' artefacts.
      env_args=("RUSTFLAGS=${RUSTFLAGS:-} -C target-feature=+simd128" CARGO_TARGET_DIR=target/wasm-simd)
      ;;
    chrome)
      chromedriver=${CHROMEDRIVER:-/usr/bin/chromedriver}
      if [ ! -x "$chromedriver" ]; then
        echo "test-wasm.sh: $chromedriver is missing; run 'bash scripts/setup.sh'" >&2
        exit 1
      fi
      env_args=(WASM_BINDGEN_USE_BROWSER=1 "CHROMEDRIVER=$chromedriver")
      ;;
    *) echo "test-wasm.sh: unknown world '$world' (valid: chrome, node, simd)" >&2; exit 2 ;;
  esac
  echo "[test-wasm] $world: cargo test --target wasm32-unknown-unknown --release --tests" >&2
  set +e
  env "${env_args[@]}" cargo test --target wasm32-unknown-unknown --release --tests \
    >"$log" 2>&1
  rc=$?
  set -e
  grep -E '^(test |running |test result:|     Running |Running headless)' "$log" >&2 || true
  passed=$(awk '/^test result:/{for(i=1;i<=NF;i++) if($(i)~/^passed/) s+=$(i-1)} END{print s+0}' "$log")
  failed=$(awk '/^test result:/{for(i=1;i<=NF;i++) if($(i)~/^failed/) s+=$(i-1)} END{print s+0}' "$log")
  if [ "$rc" -ne 0 ]; then
    echo "[test-wasm] $world: cargo test exited $rc; the last lines of $log:" >&2
    tail -30 "$log" >&2
    status=1
  fi
  if [ "$passed" -eq 0 ]; then
    echo "[test-wasm] $world: no test ran" >&2
    status=1
  fi
  [ "$failed" -ne 0 ] && status=1
  if [ "$world" = chrome ] && ! grep -q 'Running headless tests in Chrome' "$log"; then
    echo "[test-wasm] chrome: the runner never started Chrome" >&2
    status=1
  fi
  summary+=("wasm-$world: $passed passed, $failed failed")
done

for line in "${summary[@]}"; do echo "$line"; done
exit "$status"
