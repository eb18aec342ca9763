#!/bin/sh
# ctest driver: run_mcap_js_check.sh WRITER WORKDIR SOURCE_DIR EXPECTED
# Writes a sample with our Writer, installs the pinned @mcap/core into WORKDIR on demand (build tree only),
# then reads the sample with it; finally our Reader reads a file written by @mcap/core's McapWriter. Exits 77 (ctest SKIP_RETURN_CODE) when the package cannot be installed.
set -u
writer=$1 work=$2 src=$3 expected=$4
mkdir -p "$work" || exit 1
cp "$src/package.json" "$src/mcap_js_check.mjs" "$work/" || exit 1
if [ ! -f "$work/node_modules/@mcap/core/package.json" ] ||
   ! grep -q "\"version\": \"$(sed -n 's/.*"@mcap\/core": "\(.*\)".*/\1/p' "$src/package.json")\"" \
        "$work/node_modules/@mcap/core/package.json"; then
  if ! (cd "$work" && timeout 300 npm install --no-audit --no-fund --no-package-lock >npm-install.log 2>&1); then
    echo "SKIPPED: cannot install @mcap/core from the npm registry (see $work/npm-install.log)"
    exit 77
  fi
fi
"$writer" "$work/sample.mcap" || exit 1
node "$work/mcap_js_check.mjs" "$work/sample.mcap" "$expected" "$work/from_mcap_core.mcap" || exit 1
# Reverse direction: our Reader reads what the official writer wrote.
"$writer" --count "$work/from_mcap_core.mcap" "/x=70,/y=30"
