#!/bin/sh
# Coverage-guided fuzzing of the generated C (libFuzzer, ASan, UBSan), outside CI:
#   tests/c/fuzz.sh N SECONDS        e.g. tests/c/fuzz.sh 3 600
# needs clang with libFuzzer (Debian: clang-14 libclang-rt-14-dev).  The corpus
# lives in build/fuzz/corpus-nN (seeded from the instance generators by
# tests/c/fuzz_seed.py); crashes are written to build/fuzz/ as crash-*: copy
# them to tests/c/crashes/nN/ and tests/test_codegen.py replays them.
set -eu
N=$1; SECS=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
CLANG=${CLANG:-$(command -v clang || command -v clang-14)}
OUT=$ROOT/build/fuzz
mkdir -p "$OUT/corpus-n$N"
sed "s/@N@/$N/g" "$ROOT/tests/c/fuzz.c.in" > "$OUT/fuzz_n$N.c"
"$CLANG" -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
    -I "$ROOT/generated/c" -I "$ROOT/tests/c" "$OUT/fuzz_n$N.c" "$ROOT/generated/c/snm_n$N.c" \
    -o "$OUT/fuzz_n$N" -lm
"$ROOT/.venv/bin/python" "$ROOT/tests/c/fuzz_seed.py" "$N" "$OUT/corpus-n$N"
cd "$OUT"
exec "./fuzz_n$N" -max_total_time="$SECS" -max_len=1024 -print_final_stats=1 "corpus-n$N"
