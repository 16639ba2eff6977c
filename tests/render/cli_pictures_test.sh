#!/usr/bin/env bash
# End-to-end test of `sievelab render`, `sievelab porosity` and `sievelab plot` on a small run directory
# (make_test_run): pictures and animations of the right size and format, the porosity of the simple-cubic
# lattice (pi/6 = 0.5236 within 1 %), and bad input (missing files, frames out of range, odd animation
# sizes, unknown presets, columns and keys) failing with a message naming the cause and no file written.
set -u
EXE="$1"
MAKE_RUN="$2"
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$MAKE_RUN" "$DIR/run" || fail "make_test_run"

"$EXE" render "$DIR/run" --frame 0 --out "$DIR/a.png" --size 320x200 --camera bed-cutaway > "$DIR/out.txt" || fail "render: $(cat "$DIR/out.txt")"
head -c 24 "$DIR/a.png" | od -An -tx1 | tr -d ' \n' | grep -q '^89504e470d0a1a0a0000000d4948445200000140000000c8' ||
  fail "a.png is not a 320x200 PNG"
"$EXE" render "$DIR/run" --out "$DIR/b.png" --size 64x64 --color speed --colormap coolwarm > "$DIR/out.txt" || fail "render speed"
grep -q "colour: speed on coolwarm, 0 .. 2 m/s" "$DIR/out.txt" || fail "colour range line: $(cat "$DIR/out.txt")"
"$EXE" render "$DIR/run" --animate "$DIR/a.mp4" --size 64x48 > /dev/null 2> "$DIR/progress.txt" || fail "animate"
grep -q "frame 2/2" "$DIR/progress.txt" || fail "no progress line"
head -c 8 "$DIR/a.mp4" | tail -c 4 | grep -q ftyp || fail "a.mp4 is not an MP4"

"$EXE" porosity "$DIR/run/snapshots/snap_0000000100.h5" --out "$DIR/p.csv" --profile z --slices 3 > "$DIR/out.txt" || fail "porosity"
awk '/solid fraction/ && !/cross-check/ { sf = $3 + 0; if (sf < 0.5236 * 0.99 || sf > 0.5236 * 1.01) { print "solid fraction " sf; exit 1 } ; found = 1 }
     END { if (!found) exit 1 }' "$DIR/out.txt" || fail "porosity totals: $(cat "$DIR/out.txt")"
[ "$(grep -vc '^#' "$DIR/p.csv")" = 4 ] || fail "profile CSV should hold a header and 3 slices"

printf '{"classes_mm": [1, 2, 3], "partition": [0.1, 0.5, 0.9], "d25_mm": 1.5, "d50_mm": 2, "d75_mm": 2.5}' > "$DIR/s.json"
"$EXE" plot partition "$DIR/s.json" --out "$DIR/part.png" > /dev/null || fail "plot partition"
head -c 4 "$DIR/part.png" | od -An -tx1 | grep -q "89 50 4e 47" || fail "part.png is not a PNG"

expect_error() {  # expect_error PATTERN OUTPUT_FILE command...
  local pattern="$1" out="$2"
  shift 2
  if "$@" > /dev/null 2> "$DIR/err.txt"; then fail "expected an error from: $*"; fi
  grep -q -- "$pattern" "$DIR/err.txt" || fail "message '$(cat "$DIR/err.txt")' lacks '$pattern'"
  [ ! -e "$out" ] || fail "$out was written by a failing command"
  ls "$DIR" | grep -q '\.tmp\.' && fail "a temporary file was left behind"
  return 0
}
expect_error "holds 2 snapshots (frames 0..1" "$DIR/x.png" "$EXE" render "$DIR/run" --frame 2 --out "$DIR/x.png"
expect_error "no such run directory" "$DIR/x.png" "$EXE" render "$DIR/none" --out "$DIR/x.png"
expect_error "unknown camera preset 'side'" "$DIR/x.png" "$EXE" render "$DIR/run" --camera side --out "$DIR/x.png"
expect_error "needs even sizes" "$DIR/x.mp4" "$EXE" render "$DIR/run" --animate "$DIR/x.mp4" --size 65x48
expect_error "exactly one of --out" "$DIR/x.png" "$EXE" render "$DIR/run"
expect_error "does not exist" "$DIR/x.csv" "$EXE" porosity "$DIR/none.h5" --out "$DIR/x.csv"
expect_error "--box: expected 6 numbers" "$DIR/x.csv" "$EXE" porosity "$DIR/run/snapshots/snap_0000000000.h5" --box 0,0,0,1 --out "$DIR/x.csv"
expect_error "no number 'd50_mm'" "$DIR/x.png" "$EXE" plot partition <(printf '{"classes_mm": [1], "partition": [0.5], "d25_mm": 1, "d75_mm": 2}') --out "$DIR/x.png"
expect_error "unknown chart 'pie'" "$DIR/x.png" "$EXE" plot pie "$DIR/s.json" --out "$DIR/x.png"
echo PASS
