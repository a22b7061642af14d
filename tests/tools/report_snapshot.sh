#!/usr/bin/env bash
# Runs every shipped config through each command it serves and keeps the reports with
# timing fields removed, so two builds can be compared for "no behaviour change":
#   tests/tools/report_snapshot.sh BUILD_BIN OUT_DIR      # e.g. build/apps/rgeso-tune/rgeso-tune
#   diff -r OUT_A OUT_B                                  # nothing = same reports
# Each run's report.json is normalised by jq-free python (sorted keys, "seconds" and
# "redesign_time_us" dropped, the config path made relative) into OUT_DIR/<case>.json, and
# the exit code into OUT_DIR/<case>.code. Generated files other than report.json (C code,
# CSV, SVG) are copied as they are into OUT_DIR/<case>.files/.
set -u
bin=$(realpath "$1"); out=$2
here=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"; out=$(realpath "$out")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$here"
run() {  # run NAME ARGS...
  local name=$1; shift
  rm -rf "$scratch/$name"
  "$bin" "$@" -o "$scratch/$name" --quiet > /dev/null 2> "$out/$name.stderr"
  echo $? > "$out/$name.code"
  if [ -f "$scratch/$name/report.json" ]; then
    /usr/bin/python3 - "$scratch/$name/report.json" "$out/$name.json" <<'PY'
import json, sys
drop = {"seconds", "redesign_time_us", "global_seconds"}
def clean(x):
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items() if k not in drop}
    if isinstance(x, list):
        return [clean(v) for v in x]
    return x
with open(sys.argv[1]) as f:
    j = json.load(f)
with open(sys.argv[2], "w") as f:
    json.dump(clean(j), f, indent=1, sort_keys=True)
PY
    mkdir -p "$out/$name.files"
    for f in "$scratch/$name"/*; do
      case $(basename "$f") in report.json|files.json|report.md) ;; *) [ -f "$f" ] && cp "$f" "$out/$name.files/";; esac
    done
    [ -d "$out/$name.files" ] && [ -z "$(ls -A "$out/$name.files")" ] && rmdir "$out/$name.files"
  fi
}
for c in configs/*.json; do
  s=$(basename "$c" .json)
  "$bin" validate "$c" --json --quiet > "$out/validate_$s.json" 2>/dev/null; echo $? > "$out/validate_$s.code"
  if grep -q '"dob"' "$c" && ! grep -q '"b0"' "$c"; then run "dob_$s" dob "$c"; continue; fi
  grep -q '"simulation"' "$c" && run "simulate_$s" simulate "$c"
  grep -q '"anf"' "$c" && [ "$s" = vcm_anf ] && run "anf_$s" anf "$c"
  grep -q '"bsf"' "$c" && run "bsf_$s" bsf "$c"
  grep -q '"table"' "$c" && run "table_$s" table "$c" --jobs 1
  grep -q '"tradeoff"' "$c" && run "tradeoff_$s" tradeoff "$c"
  if grep -q '"design"' "$c"; then
    run "margins_$s" margins "$c"
    run "robust_$s" robust-check "$c"
    run "export_$s" export "$c" --fs 20000
  fi
  case $s in vcm_tune*|vcm_infeasible|vcm_paper) run "tune_$s" tune "$c";; esac
done
run compare_vcm_paper compare configs/vcm_paper.json
run compare_methods_bsf compare configs/vcm_bsf.json --methods rgeso,geso,bsf
run compare_methods_dob compare configs/vcm_compare_dob.json --methods rgeso,geso,bsf,dob
run robust_sweep robust-check configs/vcm_paper.json --sweep 0.05:0.15:0.05 --perturb 0.05 --samples 50
run export_auto export configs/vcm_paper.json --fs auto --delay-samples 0
run export_zoh_float export configs/vcm_paper.json --fs 5000 --method zoh --delay-samples 2
run tradeoff_pm tradeoff configs/vcm_tune.json --goal phase_margin_min_deg --values 20:40:3
"$bin" schema > "$out/schema.json" 2>/dev/null; echo $? > "$out/schema.code"
echo "snapshot in $out"
