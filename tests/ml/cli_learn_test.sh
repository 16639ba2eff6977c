#!/usr/bin/env bash
# End-to-end test of `sievelab learn`: train / predict on noise-free linear data (the prediction must equal the
# generating function y = 1 + 2 A - 3 f to 1e-9: least squares on exact data) and the bad-input errors
# (non-zero exit, a message naming the cause, no output file written).
set -u
EXE="$1"
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

{
  echo "A [mm],f [Hz],y [1/s]"
  for a in 0 1 2 3; do for f in 0 0.5 1 1.5 2; do
    awk -v a="$a" -v f="$f" 'BEGIN { printf "%s,%s,%.17g\n", a, f, 1 + 2 * a - 3 * f }'
  done; done
} > "$DIR/data.csv"
printf 'A,f\n1.25,0.75\n4,1\n' > "$DIR/query.csv"

"$EXE" learn train "$DIR/data.csv" --learner linear --features A,f --targets y --out "$DIR/m.json" > /dev/null || fail "train"
"$EXE" learn predict "$DIR/m.json" "$DIR/query.csv" > "$DIR/pred.csv" 2> "$DIR/warn.txt" || fail "predict"
awk -F, 'NR == 2 { d = $1 - 1.25; if (d < 0) d = -d; if (d > 1e-9) { print "row 1 predicted " $1 ", expected 1.25"; exit 1 } }
         NR == 3 { d = $1 - 6.0;  if (d < 0) d = -d; if (d > 1e-9) { print "row 2 predicted " $1 ", expected 6"; exit 1 } }' \
  "$DIR/pred.csv" || fail "prediction values"
grep -q "row 1: A = 4 mm lies outside the training range \[0, 3\]" "$DIR/warn.txt" || fail "range warning: $(cat "$DIR/warn.txt")"

expect_error() {  # expect_error PATTERN OUTPUT_FILE command...
  local pattern="$1" out="$2"
  shift 2
  if "$@" > /dev/null 2> "$DIR/err.txt"; then fail "expected an error from: $*"; fi
  grep -q -- "$pattern" "$DIR/err.txt" || fail "message '$(cat "$DIR/err.txt")' lacks '$pattern'"
  [ ! -e "$out" ] || fail "$out was written despite the error"
}
expect_error "no column 'g'" "$DIR/x.json" "$EXE" learn train "$DIR/data.csv" --learner linear --features A,g --targets y --out "$DIR/x.json"
printf 'A,f,y\n1,2,abc\n' > "$DIR/bad.csv"
expect_error "'abc' is not a number" "$DIR/x.json" "$EXE" learn train "$DIR/bad.csv" --learner linear --features A,f --targets y --out "$DIR/x.json"
printf 'A,f,y\n1,nan,2\n' > "$DIR/nan.csv"
expect_error "not finite" "$DIR/x.json" "$EXE" learn train "$DIR/nan.csv" --learner linear --features A,f --targets y --out "$DIR/x.json"
head -4 "$DIR/data.csv" > "$DIR/few.csv"
expect_error "too few rows for the split" "$DIR/x.csv" "$EXE" learn compare "$DIR/few.csv" --features A,f --targets y --out "$DIR/x"
sed 's/"version": 1/"version": 99/' "$DIR/m.json" > "$DIR/v99.json"
expect_error "model file version 99" "$DIR/p.csv" "$EXE" learn predict "$DIR/v99.json" "$DIR/query.csv" --out "$DIR/p.csv"
# process model (Eq. 4.5-4.8) with an exactly learned f_p: P1 = 0.5 I1 (class 2 never passes). Two segments
# leave 0.25 of class 1 and all of class 2 in the overflow: partition = [0.25, 1], so d25 = d1 = 1 mm.
{
  echo "I1,P1"
  for i in 10 20 40 80 160 320; do awk -v i="$i" 'BEGIN { printf "%s,%.17g\n", i, 0.5 * i }'; done
} > "$DIR/fp.csv"
"$EXE" learn train "$DIR/fp.csv" --learner linear --features I1 --targets P1 --out "$DIR/fp.json" > /dev/null || fail "train f_p"
"$EXE" learn process "$DIR/fp.json" --sizes 1,2 --feed 100,50 --segment 2:30:11 --segment 2.5:30:9 > "$DIR/process.json" \
  || fail "process"
# the deck-level overflow is the first "overflow" key (keys are sorted: feed, overflow, partition, segments)
tr -d ' \n' < "$DIR/process.json" | grep -o '"overflow":\[[^]]*\]' | head -1 | tr -d '"overflow:[]' |
  awk -F, '{ a = $1 - 25; b = $2 - 50; if (a < 0) a = -a; if (b < 0) b = -b; exit !(a < 1e-9 && b < 1e-9) }' ||
  fail "process overflow: $(cat "$DIR/process.json")"
expect_error "expected A:f:theta" "$DIR/none" "$EXE" learn process "$DIR/fp.json" --sizes 1,2 --feed 100,50 --segment 2:30
# active learning (issue 8 section 4) on a class boundary b > a: the curves and the summary are written, and
# an initial design larger than the pool is refused with nothing written
{
  echo "a,b,label"
  for i in $(seq 0 14); do for j in $(seq 0 14); do
    awk -v i="$i" -v j="$j" 'BEGIN { printf "%.6g,%.6g,%d\n", i / 14, j / 14, (j > i) }'
  done; done
} > "$DIR/cls.csv"
"$EXE" learn active "$DIR/cls.csv" --features a,b --target label --task classification --initial 6 --per-round 3 \
  --max-cases 30 --repeats 2 --goal 0.9 --out "$DIR/act" > "$DIR/act.txt" || fail "learn active"
[ "$(wc -l < "$DIR/act.csv")" -eq 10 ] || fail "learn active: $(wc -l < "$DIR/act.csv") lines in the curve, expected 10"
grep -q '"cases_to_reach_goal"' "$DIR/act.json" || fail "learn active: no cases_to_reach_goal"
expect_error "larger than the pool" "$DIR/big.json" "$EXE" learn active "$DIR/cls.csv" --features a,b --target label \
  --initial 500 --out "$DIR/big"
echo "PASS"
