#!/usr/bin/env bash
# Build the libFuzzer target with clang (AddressSanitizer + UBSan) and run it
# for a fixed time from a fixed seed, starting from a copy of tests/corpus.
#   run_fuzz.sh FIRMWARE_DIR WORK_DIR [SECONDS] [SEED]
set -euo pipefail
fw=$(cd "$1" && pwd)
work=$2
secs=${3:-20}
seed=${4:-1}
mkdir -p "$work"
if ! command -v clang >/dev/null || ! echo 'int LLVMFuzzerTestOneInput(const char*d,unsigned long n){return 0;}' \
        | clang -x c -fsanitize=fuzzer -o "$work/probe" - 2>/dev/null; then
    "$fw/tools/build-sdcc.sh" --test-deps
fi
clang -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
    -I"$fw/protocol" -I"$fw/src" \
    "$fw/tests/fuzz_parser.c" "$fw/src/app.c" "$fw/src/servo.c" "$fw/src/encoder.c" \
    "$fw/src/cmd_timeout.c" "$fw/protocol/hmv_protocol.c" -o "$work/fuzz_parser"
rm -rf "$work/corpus"
cp -r "$fw/tests/corpus" "$work/corpus"
"$work/fuzz_parser" -seed="$seed" -max_total_time="$secs" -max_len=512 -timeout=10 \
    -print_final_stats=1 "$work/corpus"
echo "fuzz_parser: $secs s from seed $seed without a crash"
