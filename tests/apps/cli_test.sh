#!/usr/bin/env bash
# Command-line tests of dem2d / dem3d: exit codes, messages and JSON keys on
# good and bad input.
#
#   bash cli_test.sh <dem2d> <dem3d> <data_dir>
#
# Prints one line per check (PASS/FAIL) and a summary; exits non-zero when
# any check failed.
set -u

if [ $# -ne 3 ]; then
  echo "usage: $0 <dem2d> <dem3d> <data_dir>" >&2
  exit 2
fi
DEM2D=$1
DEM3D=$2
DATA_DIR=$3
for exe in "$DEM2D" "$DEM3D"; do
  if [ ! -x "$exe" ]; then
    echo "FAIL: $exe is not an executable" >&2
    exit 1
  fi
done
if ! command -v python3 >/dev/null 2>&1; then
  echo "FAIL: python3 is needed to parse the JSON output" >&2
  exit 1
fi
# The data files (slip thresholds) come from the source tree.
export DEM_DATA_DIR="$DATA_DIR"

WORK=$(mktemp -d "${TMPDIR:-/tmp}/dem_cli_test.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
OUT=$WORK/stdout
ERR=$WORK/stderr

n_pass=0
n_fail=0
failed=()

pass() {
  echo "PASS: $1"
  n_pass=$((n_pass + 1))
}

# fail NAME REASON: reports the failure with the last command's output.
fail() {
  echo "FAIL: $1: $2"
  echo "      command: ${LAST_CMD:-}"
  echo "      exit code: ${RC:-}"
  if [ -s "$OUT" ]; then
    echo "      stdout (first lines):"
    head -n 15 "$OUT" | sed 's/^/        /'
  fi
  if [ -s "$ERR" ]; then
    echo "      stderr (first lines):"
    head -n 15 "$ERR" | sed 's/^/        /'
  fi
  n_fail=$((n_fail + 1))
  failed+=("$1")
}

# run CMD ARGS...: runs the command, stdout to $OUT, stderr to $ERR, exit code in RC.
run() {
  LAST_CMD="$*"
  "$@" >"$OUT" 2>"$ERR"
  RC=$?
}

# expect_ok NAME CMD...: exit code 0.
expect_ok() {
  local name=$1
  shift
  run "$@"
  if [ "$RC" -eq 0 ]; then pass "$name"; else fail "$name" "expected exit code 0"; fi
}

# expect_ok_stdout NAME WORD CMD...: exit code 0 and WORD on stdout.
expect_ok_stdout() {
  local name=$1 word=$2
  shift 2
  run "$@"
  if [ "$RC" -ne 0 ]; then
    fail "$name" "expected exit code 0"
  elif ! grep -qF -- "$word" "$OUT"; then
    fail "$name" "stdout does not contain '$word'"
  else
    pass "$name"
  fi
}

# expect_warning NAME WORD CMD...: exit code 0, a report on stdout and WORD on stderr.
expect_warning() {
  local name=$1 word=$2
  shift 2
  run "$@"
  if [ "$RC" -ne 0 ]; then
    fail "$name" "expected exit code 0"
  elif ! grep -qiF -- "$word" "$ERR"; then
    fail "$name" "stderr does not mention '$word'"
  elif ! grep -qF -- "warning" "$ERR"; then
    fail "$name" "stderr does not say 'warning'"
  elif [ ! -s "$OUT" ]; then
    fail "$name" "no report on stdout"
  else
    pass "$name"
  fi
}

# expect_input_error NAME "WORD1|WORD2|..." CMD...: exit code 2, nothing on
# stdout, and every word (case-insensitive, '|'-separated, may be empty) on stderr.
expect_input_error() {
  local name=$1 words=$2
  shift 2
  run "$@"
  local w missing=""
  if [ -n "$words" ]; then
    local IFS='|'
    for w in $words; do
      grep -qiF -- "$w" "$ERR" || missing="$missing '$w'"
    done
  fi
  if [ "$RC" -ne 2 ]; then
    fail "$name" "expected exit code 2 (bad input)"
  elif [ -s "$OUT" ]; then
    fail "$name" "expected nothing on stdout"
  elif [ ! -s "$ERR" ]; then
    fail "$name" "expected a message on stderr"
  elif [ -n "$missing" ]; then
    fail "$name" "stderr does not mention$missing"
  else
    pass "$name"
  fi
}

# json_check NAME PYTHON: runs PYTHON with `j` the JSON object parsed from the
# last command's stdout; the check passes when it exits 0 (use assert).
json_check() {
  local name=$1 code=$2
  local msg
  if [ "$RC" -ne 0 ]; then
    fail "$name" "expected exit code 0"
    return
  fi
  if msg=$(python3 -c '
import json, math, sys
with open(sys.argv[1]) as f:
    j = json.load(f)
exec(sys.argv[2])
' "$OUT" "$code" 2>&1); then
    pass "$name"
  else
    fail "$name" "JSON check failed: $(echo "$msg" | tail -n 3 | tr '\n' ' ')"
  fi
}

# The keys of the roughness report and of each of its layers.
ROUGHNESS_KEYS='
for k in ("convention", "dim", "phi", "Ra", "Rp", "class", "layers"):
    assert k in j, "missing key " + k
assert isinstance(j["layers"], list) and len(j["layers"]) >= 2, "layers: %r" % (j["layers"],)
for l in j["layers"]:
    for k in ("index", "particles", "voids", "Ra_mean", "Ra_std", "Ra_min", "Ra_max", "w", "eta"):
        assert k in l, "layer %r: missing key %s" % (l.get("index"), k)
for k in ("phi", "Ra", "Rp"):
    assert isinstance(j[k], (int, float)) and math.isfinite(j[k]), k
'

# --- Built-in examples ----------------------------------------------------------

expect_ok_stdout "dem3d roughness (built-in example) prints R_a" "R_a" "$DEM3D" roughness
expect_ok_stdout "dem2d roughness (built-in example) prints R_a" "R_a" "$DEM2D" roughness

run "$DEM3D" roughness --json
json_check "dem3d roughness --json: keys" "$ROUGHNESS_KEYS
assert j[\"dim\"] == 3, j[\"dim\"]
assert j[\"convention\"] == \"geometric\", j[\"convention\"]"

run "$DEM2D" roughness --json
json_check "dem2d roughness --json: keys" "$ROUGHNESS_KEYS
assert j[\"dim\"] == 2, j[\"dim\"]"

# --- A dense stream-wise hexagonal layer: R_a = 1/sqrt(3) (geometric), 1/4 (printed)

DENSE=$WORK/dense.csv
read -r LX LZ < <(python3 - "$DENSE" <<'EOF'
import math, sys
d = 0.005
gap = d * math.sqrt(3) / 2
rows, per_row = 6, 4
with open(sys.argv[1], "w") as f:
    f.write("x,y,z,d\n")
    for r in range(rows):
        for k in range(per_row):
            z = (k + (0.5 if r % 2 else 0.0)) * d
            f.write("%.17g,%.17g,%.17g,%.17g\n" % (r * gap, 0.0025, z, d))
print("%.17g %.17g" % (rows * gap, per_row * d))
EOF
)
LAYER2='
layer = [l for l in j["layers"] if l["index"] == 2]
assert len(layer) == 1, "no layer 2 in %r" % ([l["index"] for l in j["layers"]],)
layer = layer[0]
assert layer["particles"] == 24, layer["particles"]
'
run "$DEM3D" roughness --base "$DENSE" --phi 1 --box-x "$LX" --box-z "$LZ" --json
json_check "dem3d dense hexagonal layer: Ra_mean = 1/sqrt(3)" "$LAYER2
assert abs(layer[\"Ra_mean\"] - 1 / math.sqrt(3)) <= 1e-9, layer[\"Ra_mean\"]"
run "$DEM3D" roughness --base "$DENSE" --phi 1 --box-x "$LX" --box-z "$LZ" --convention printed --json
json_check "dem3d dense hexagonal layer, --convention printed: Ra_mean = 0.25" "$LAYER2
assert j[\"convention\"] == \"printed\", j[\"convention\"]
assert abs(layer[\"Ra_mean\"] - 0.25) <= 1e-9, layer[\"Ra_mean\"]"

# --- Bad input: exit code 2, a message naming the file and line, nothing on stdout

# bad_file NAME CONTENT: writes a 3D base file (box line added) and prints its path.
bad_file() {
  local f=$WORK/$1
  printf '%b' "$2" >"$f"
  echo "$f"
}
GOOD_ROWS='0.001,0.0025,0.0025,0.005\n0.006,0.0025,0.0025,0.005\n0.0035,0.0025,0.007,0.005\n'

f=$(bad_file nonnumber.csv "# box 0.05 0.05\nx,y,z,d\n0.001,0.0025,0.0025,0.005\n0.006,abc,0.0025,0.005\n")
expect_input_error "non-number in a row" "nonnumber.csv:4:|abc|number" \
  "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file missingcol.csv "# box 0.05 0.05\nx,y,d\n0.001,0.0025,0.005\n")
expect_input_error "missing column" "missingcol.csv:2:|missing|'z'" \
  "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file extracol.csv "# box 0.05 0.05\nx,y,z,d,colour\n0.001,0.0025,0.0025,0.005,1\n")
expect_input_error "extra column" "extracol.csv:2:|colour" \
  "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file nan.csv "# box 0.05 0.05\nx,y,z,d\n${GOOD_ROWS}NaN,0.0025,0.0025,0.005\n")
expect_input_error "NaN coordinate" "nan.csv:6:|'NaN'" \
  "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file negd.csv "# box 0.05 0.05\nx,y,z,d\n0.001,0.0025,0.0025,-0.005\n")
expect_input_error "negative diameter" "negd.csv:3:|positive" \
  "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file negd2d.csv "# box 0.05\nx,y,d\n0.001,0.0025,-0.005\n")
expect_input_error "negative diameter (2D)" "negd2d.csv:3:|positive" \
  "$DEM2D" roughness --base "$f" --phi 1

expect_input_error "unknown --convention value" "--convention|foo" \
  "$DEM3D" roughness --convention foo
expect_input_error "--phi 0" "--phi" "$DEM3D" roughness --phi 0
expect_input_error "--phi -1" "--phi" "$DEM3D" roughness --phi -1
expect_input_error "--phi 0 (2D)" "--phi" "$DEM2D" roughness --phi 0

GOOD=$(bad_file good.csv "# box 0.05 0.05\nx,y,z,d\n$GOOD_ROWS")
expect_input_error "missing --phi with --input" "--phi" \
  "$DEM3D" roughness --base "$GOOD"

f=$(bad_file wallabove.csv "# box 0.05 0.05\n# wall 0.01\nx,y,z,d\n$GOOD_ROWS")
expect_input_error "a flat plane above the base" "wallabove.csv:2:|above the top" \
  "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file nobox.csv "x,y,z,d\n$GOOD_ROWS")
expect_input_error "no box given" "nobox.csv|box" \
  "$DEM3D" roughness --base "$f" --phi 1

# A layer of one particle (a stray particle on top of a base): two voids of
# half the box, each of weight A_cr/A = (3 sqrt(3)/4 d^2)/(1250 mm^2) = 0.02598
# at Phi = 1, capped roughness 1: R_a = 0.02598.
f=$(bad_file oneparticle.csv "# box 0.05 0.05\nx,y,z,d\n0.01,0.0025,0.01,0.005\n")
expect_ok_stdout "3D layer of one particle" "R_a = 0.02598" "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file poly.csv "# box 0.05 0.05\nx,y,z,d\n0.01,0.0025,0.01,0.005\n0.02,0.0025,0.01,0.006\n0.015,0.0025,0.03,0.005\n")
expect_input_error "polydisperse base" "poly.csv|polydisperse" \
  "$DEM3D" roughness --base "$f" --phi 1

run "$DEM3D" roughness --base "$WORK/does_not_exist.csv" --phi 1
if [ "$RC" -eq 0 ]; then
  fail "missing input file" "expected a non-zero exit code"
elif ! grep -qF "does_not_exist.csv" "$ERR"; then
  fail "missing input file" "stderr does not name the file"
elif [ -s "$OUT" ]; then
  fail "missing input file" "expected nothing on stdout"
else
  pass "missing input file (exit code $RC)"
fi

expect_input_error "unknown command" "frobnicate" "$DEM3D" frobnicate
expect_input_error "unknown command (2D)" "frobnicate" "$DEM2D" frobnicate
expect_input_error "dem3d bounds --phi-step 0" "--phi-step" "$DEM3D" bounds --phi-step 0

# --- Warnings ------------------------------------------------------------------

f=$(bad_file outside.csv "# box 0.05 0.05\nx,y,z,d\n0.001,0.0025,0.0025,0.005\n0.056,0.0025,0.0025,0.005\n0.0035,0.0025,0.007,0.005\n")
expect_warning "particle outside the box is wrapped" "wrapped" \
  "$DEM3D" roughness --base "$f" --phi 1

f=$(bad_file overlap.csv "# box 0.05 0.05\nx,y,z,d\n${GOOD_ROWS}0.002,0.0025,0.0025,0.005\n")
expect_warning "overlapping particles warn" "overlapping" \
  "$DEM3D" roughness --base "$f" --phi 1

# --- bounds --------------------------------------------------------------------

expect_ok_stdout "dem3d bounds prints a table with 'phi'" "phi" "$DEM3D" bounds
expect_ok_stdout "dem2d bounds prints a table with 'phi'" "phi" "$DEM2D" bounds

run "$DEM3D" bounds --json --phi-min 1 --phi-max 1
json_check "dem3d bounds --json at Phi = 1: upper 1, lower 1/sqrt(3)" '
assert j["dim"] == 3, j["dim"]
assert len(j["rows"]) == 1, len(j["rows"])
r = j["rows"][0]
assert abs(r["phi"] - 1) <= 1e-12, r["phi"]
assert abs(r["upper"] - 1) <= 1e-12, r["upper"]
assert abs(r["lower"] - 1 / math.sqrt(3)) <= 1e-9, r["lower"]
'

run "$DEM2D" bounds --json --phi-min 1 --phi-max 1
json_check "dem2d bounds --json at Phi = 1: lower 0.5, eta_optimal pi/8" '
assert j["dim"] == 2, j["dim"]
assert len(j["rows"]) == 1, len(j["rows"])
r = j["rows"][0]
assert abs(r["lower"] - 0.5) <= 1e-12, r["lower"]
assert abs(r["eta_optimal"] - math.pi / 8) <= 1e-9, r["eta_optimal"]
'

# --- ParaView output --------------------------------------------------------------

expect_ok "dem3d roughness --vtk writes particles and voids" "$DEM3D" roughness --vtk "$WORK/ex.vtp"
if [ -s "$WORK/ex.vtp" ] && [ -s "$WORK/ex_voids.vtp" ] && grep -q "Ra_mean" "$WORK/ex.vtp" \
   && grep -q '"w"' "$WORK/ex_voids.vtp"; then
  pass "the .vtp files exist and carry Ra_mean and w"
else
  fail "the .vtp files exist and carry Ra_mean and w" "missing file or array"
fi
expect_ok "dem2d roughness --vtk writes particles" "$DEM2D" roughness --vtk "$WORK/ex2.vtp"
if [ -s "$WORK/ex2.vtp" ] && [ ! -e "$WORK/ex2_voids.vtp" ]; then pass "2D: one .vtp file"
else fail "2D: one .vtp file" "expected ex2.vtp only"; fi
expect_input_error "--vtk without .vtp" "--vtk|.vtp" "$DEM3D" roughness --vtk "$WORK/ex.txt"
if [ ! -e "$WORK/ex.txt" ]; then pass "--vtk refused: nothing written"
else fail "--vtk refused: nothing written" "ex.txt exists"; fi

# --- base: generators of Table I ---------------------------------------------------

BASE_KEYS='
for k in ("type", "method", "d", "phi", "box", "particles", "Hb", "Hb_over_d", "wall", "top", "eta", "psi6", "Ra", "Rp", "class", "roughness"):
    assert k in j, "missing key " + k
'
run "$DEM3D" base --type hex --json --out "$WORK/hex.csv" --vtk "$WORK/hex.vtp"
json_check "dem3d base --type hex --json: keys and closed form" "$BASE_KEYS
assert j[\"type\"] == \"hex\"
assert abs(j[\"Ra\"] - 0.57735) < 1e-4, j[\"Ra\"]
assert abs(j[\"eta\"][0] - 0.6046) < 1e-4, j[\"eta\"]
assert abs(j[\"Hb_over_d\"] - 1.0) < 1e-12, j[\"Hb_over_d\"]"
if [ -s "$WORK/hex.csv" ] && [ -s "$WORK/hex.vtp" ] && [ -s "$WORK/hex_voids.vtp" ]; then pass "base --out/--vtk write the files"
else fail "base --out/--vtk write the files" "missing hex.csv, hex.vtp or hex_voids.vtp"; fi
run "$DEM3D" roughness --base "$WORK/hex.csv" --phi 1 --json
json_check "the written base reads back with the same R_a" "assert abs(j[\"Ra\"] - 0.57735) < 1e-4, j[\"Ra\"]"
# --png: a picture drawn offscreen (gnuplot pngcairo), its script beside it.
for dim in 2 3; do
  prog=$DEM3D; [ $dim = 2 ] && prog=$DEM2D
  rm -f "$WORK/pic$dim.png" "$WORK/pic$dim.gp"
  run "$prog" base --type poured --hb 1.4 --png "$WORK/pic$dim.png"
  if [ "$RC" -eq 0 ] && [ "$(head -c 4 "$WORK/pic$dim.png" | od -An -c | tr -d ' ')" = "211PNG" ] && grep -q "pngcairo" "$WORK/pic$dim.gp"; then
    pass "dem${dim}d base --png: a PNG and its gnuplot script"
  else fail "dem${dim}d base --png: a PNG and its gnuplot script" "no PNG (rc $RC)"; fi
done
run "$DEM3D" roughness --base "$WORK/hex.csv" --phi 1 --png "$WORK/hexpic.png"
if [ "$RC" -eq 0 ] && [ -s "$WORK/hexpic.png" ] && [ "$(grep -c 'polygon' "$WORK/hexpic.gp")" -gt 10 ]; then
  pass "roughness --png: the top layer's voids drawn"
else fail "roughness --png: the top layer's voids drawn" "no PNG or no voids in the script"; fi
expect_input_error "--png needs a .png name, refused before any work" "--png|.png" \
  "$DEM3D" roughness --base "$WORK/hex.csv" --phi 1 --png "$WORK/hexpic.svg"

# Old option names still accepted, with the same result; both names at once refused.
run "$DEM3D" base --type layer --eta 0.3 --seed 3 --json
cp "$OUT" "$WORK/old_seed.json"
run "$DEM3D" roughness --input "$WORK/hex.csv" --phi 1 --json
cp "$OUT" "$WORK/old_input.json"
run "$DEM3D" roughness --base "$WORK/hex.csv" --phi 1 --json
if cmp -s "$OUT" "$WORK/old_input.json"; then pass "roughness --input (old name of --base) gives the same report"
else fail "roughness --input (old name of --base) gives the same report" "the reports differ"; fi
expect_input_error "roughness --base with --input refused" "--base|--input|not both" \
  "$DEM3D" roughness --base "$WORK/hex.csv" --input "$WORK/hex.csv" --phi 1
expect_input_error "base --base-seed with --seed refused" "--base-seed|--seed|not both" \
  "$DEM3D" base --type layer --eta 0.3 --seed 3 --base-seed 3
run "$DEM3D" base --type layer --eta 0.3 --base-seed 3 --json
if cmp -s "$OUT" "$WORK/old_seed.json"; then pass "base --seed (old name of --base-seed) gives the same base"
else fail "base --seed (old name of --base-seed) gives the same base" "the reports differ"; fi
json_check "dem3d base --type layer: eta within 1 %, psi6 reported" "$BASE_KEYS
assert abs(j[\"eta\"][0] / 0.3 - 1) < 0.01, j[\"eta\"]
assert j[\"psi6\"] is not None and 0 <= j[\"psi6\"] <= 1"
run "$DEM2D" base --type staggered --delta 1.2 --json
json_check "dem2d base --type staggered: thickness delta*d" "assert abs(j[\"Hb_over_d\"] - 1.2) < 1e-9, j[\"Hb_over_d\"]
assert j[\"roughness\"][\"critical\"][\"model\"] == \"staggered\", j[\"roughness\"][\"critical\"]"
# A line whose gaps fit a flow disc whole (eps = Phi = 1: gap d) traps flow
# particles: the report counts those voids and warns; eps = 0.4 does not.
run "$DEM2D" base --type line --eps 1 --json
json_check "a base whose voids admit a flow particle: open_fraction 1, warned" "top = j[\"roughness\"][\"layers\"][-1]
assert top[\"open_fraction\"] == 1, top
assert j[\"open_fraction\"] == [1], j[\"open_fraction\"]
assert any(\"trapped\" in w for w in j[\"roughness\"][\"warnings\"]), j[\"roughness\"][\"warnings\"]"
if grep -q "trapped" "$ERR"; then pass "base: the trapping warning on standard error"
else fail "base: the trapping warning on standard error" "no warning"; fi
run "$DEM2D" base --type line --eps 0.4 --json
json_check "a base whose voids do not admit a flow particle: open_fraction 0, no warning" "top = j[\"roughness\"][\"layers\"][-1]
assert top[\"open_fraction\"] == 0, top
assert j[\"open_fraction\"] == [0], j[\"open_fraction\"]
assert not j[\"roughness\"][\"warnings\"], j[\"roughness\"][\"warnings\"]"
# The 3D optimal packing (Eq. 10): every void of its top layer is the most
# stable one and traps a flow sphere, below it the dense layer traps none.
run "$DEM3D" base --type optimal --layers 2 --json
json_check "dem3d base --type optimal --layers 2: open_fraction 0 then 1" "assert j[\"open_fraction\"] == [0, 1], j[\"open_fraction\"]"

# A base built for a section IV.D critical model carries it in its file, so
# that roughness (and chute, and its restart) evaluate it with that model.
for spec in "staggered|--delta 1.2" "arcs|--delta 0.5 --eps 1"; do
  IFS='|' read -r model args <<<"$spec"
  # shellcheck disable=SC2086
  run "$DEM2D" base --type "$model" $args --json --out "$WORK/$model.csv"
  ra_base=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["Ra"])' "$OUT" 2>/dev/null)
  if grep -q "^# critical $model " "$WORK/$model.csv"; then pass "base --type $model: '# critical' in the file"
  else fail "base --type $model: '# critical' in the file" "no '# critical $model' line"; fi
  run "$DEM2D" roughness --base "$WORK/$model.csv" --phi 1 --json
  json_check "roughness of a $model base file: the file's model, the base's R_a" "assert j[\"critical\"][\"model\"] == \"$model\", j[\"critical\"]
assert abs(j[\"Ra\"] - $ra_base) < 1e-12, (j[\"Ra\"], $ra_base)"
  expect_input_error "roughness --delta alone on a $model file" "--delta without --critical" \
    "$DEM2D" roughness --base "$WORK/$model.csv" --phi 1 --delta 0.7
  run "$DEM2D" roughness --base "$WORK/$model.csv" --phi 1 --critical standard --json
  json_check "roughness --critical standard overrides the file's $model" "assert j[\"critical\"][\"model\"] == \"standard\", j[\"critical\"]
assert abs(j[\"Ra\"] - $ra_base) > 1e-3, (j[\"Ra\"], $ra_base)"
done
run "$DEM3D" base --target-ra 0.7 --json
json_check "dem3d base --target-ra 0.7 reaches it" "assert j[\"design\"][\"reached\"] is True, j[\"design\"]
assert abs(j[\"Ra\"] - 0.7) <= 0.02, j[\"Ra\"]"
run "$DEM3D" base --type flat --out "$WORK/flat.csv"
run "$DEM3D" roughness --base "$WORK/flat.csv" --phi 1 --json
json_check "a flat base file has R_a = 0" "assert j[\"Ra\"] == 0 and j[\"class\"] == \"slip\", j[\"Ra\"]"
expect_input_error "--target-ra above 1 refused (R_a <= 1 by definition)" "(0, 1]" "$DEM2D" base --target-ra 1.5
# Section IV.D bases that are not lines of discs: their R_a, no file.
run "$DEM2D" base --type triangles --delta 0.5 --eps 1 --json
json_check "dem2d base --type triangles: right-angled teeth at spacing 2 b, R_a = 0.5" \
  "assert abs(j[\"Ra\"] - 0.5) < 1e-12 and j[\"contact\"] == \"flanks\", j"
run "$DEM2D" base --type drum --drum-radius 1000 --eps 0.4 --phi 1 --json
json_check "dem2d base --type drum: a large drum is the line of discs (R_a 0.7)" "assert abs(j[\"Ra\"] - 0.7) < 1e-4, j"
expect_input_error "base --type drum without --drum-radius" "--drum-radius" "$DEM2D" base --type drum
expect_input_error "base --type triangles --out refused (a profile, no particles)" "--out|profile" \
  "$DEM2D" base --type triangles --out "$WORK/teeth.csv"
expect_input_error "chute --base-type triangles refused" "triangles|not a periodic" \
  "$DEM2D" chute --base-type triangles --time 0.01 --out "$WORK/teeth_chute"
expect_input_error "dem2d roughness: --convention is 3D only" "--convention" "$DEM2D" roughness --convention printed
expect_input_error "dem2d bounds: --convention is 3D only" "--convention" "$DEM2D" bounds --convention printed

for bad in "layer|--eta|--type layer --eta -0.1" "layer|close packing|--type layer --eta 0.7" \
           "poured|--hb|--type poured --hb 0.5" "box|smaller|--type hex --box-x 0.001" \
           "pyramid|--type|--type pyramid" "target|number|--target-ra abc" "hex|--type|--type hex --target-ra 0.5"; do
  IFS='|' read -r label words args <<<"$bad"
  rm -f "$WORK/bad.csv"
  # shellcheck disable=SC2086
  expect_input_error "dem3d base $args" "$words" "$DEM3D" base $args --out "$WORK/bad.csv"
  if [ ! -e "$WORK/bad.csv" ]; then pass "dem3d base $args: no file"
  else fail "dem3d base $args: no file" "bad.csv was written"; fi
done
expect_input_error "dem2d base --type staggered --delta 2" "--delta|1.866" "$DEM2D" base --type staggered --delta 2
expect_input_error "dem2d base --type hex (3D only)" "--type|line" "$DEM2D" base --type hex

# --- Base files of other codes (tests/data/bases, made by LAMMPS) -------------

FIX="$(cd "$(dirname "${BASH_SOURCE[0]}")/../data/bases" && pwd)"
run "$DEM3D" roughness --base "$FIX/dense_z.dump" --phi 1 --json
json_check "roughness of a LAMMPS dump, z up: 0.577, the axis named" '
assert abs(j["Ra"] - 1 / math.sqrt(3)) < 1e-9, j["Ra"]
s = j["source"]
assert s["format"] == "lammps-dump" and s["vertical"] == "z", s
assert s["particles_in_file"] == 80 and s["particles_taken"] == 80 and s["particles_left_out"] == 0, s
assert "non-periodic" in s["vertical_reason"], s'
run "$DEM3D" roughness --base "$FIX/poured_with_flow_z.dump" --phi 1 --types 1 --json
json_check "roughness --types 1 of a dump holding base and flow" '
s = j["source"]
assert s["particles_in_file"] == 222 and s["particles_taken"] == 78, s
assert s["selection"] == "types 1", s'
expect_ok_stdout "roughness of a LIGGGHTS VTK file with --box-x/--box-z" "R_a = 0.83" \
  "$DEM3D" roughness --base "$FIX/liggghts_poured_z.vtk" --phi 1 --box-x 0.04 --box-z 0.04
expect_input_error "a VTK file without a box" "no periodic box|--box-x" \
  "$DEM3D" roughness --base "$FIX/liggghts_poured_z.vtk" --phi 1
expect_ok_stdout "dem2d roughness of a LAMMPS 2D data file" "R_a = 0.7 " \
  "$DEM2D" roughness --base "$FIX/line2d.data" --phi 1
f=$(bad_file zup.csv "# box 0.04 0.0433\nx,y,z,d\n0.0025,0.0,0.0025,0.005\n0.0075,0.0,0.0025,0.005\n0.0125,0.0,0.0025,0.005\n0.0175,0.0,0.0025,0.005\n0.0225,0.0,0.0025,0.005\n0.0275,0.0,0.0025,0.005\n0.0325,0.0,0.0025,0.005\n0.0025,0.02,0.0025,0.005\n0.0075,0.03,0.0025,0.005\n0.0125,0.04,0.0025,0.005\n")
rm -f "$WORK/zup.vtp"
expect_input_error "a CSV with z up asks for --vertical z" "zup.csv|--vertical z" \
  "$DEM3D" roughness --base "$f" --phi 1 --vtk "$WORK/zup.vtp"
if [ ! -e "$WORK/zup.vtp" ]; then pass "refused base: no .vtp written"; else fail "refused base: no .vtp written" "zup.vtp exists"; fi
head -c 1500 "$FIX/poured_z.dump.gz" > "$WORK/cut.dump.gz"
expect_input_error "a gzip dump cut short" "cut.dump.gz|cut short" "$DEM3D" roughness --base "$WORK/cut.dump.gz" --phi 1
expect_input_error "--types that select nothing" "--types 5|select no particle" \
  "$DEM3D" roughness --base "$FIX/poured_with_flow_z.dump" --phi 1 --types 5
expect_input_error "a bad --vertical" "--vertical|-z" "$DEM3D" roughness --base "$FIX/dense_z.dump" --phi 1 --vertical w
expect_input_error "an unknown --format" "--format|lammps-dump" "$DEM3D" roughness --base "$FIX/dense_z.dump" --phi 1 --format pdb
expect_input_error "--format forced on the wrong file" "dense_z.dump|not a LAMMPS data file" \
  "$DEM3D" roughness --base "$FIX/dense_z.dump" --phi 1 --format lammps-data
expect_input_error "reading options without --base" "--vertical|--base" "$DEM3D" roughness --vertical z
for ext in data vtp csv; do
  rm -f "$WORK/rt.$ext"
  run "$DEM3D" base --type poured --hb 1.4 --seed 3 --out "$WORK/rt.$ext" --json
  ra_w=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["Ra"])' "$OUT" 2>/dev/null)
  run "$DEM3D" roughness --base "$WORK/rt.$ext" --phi 1 --json
  json_check "base --out rt.$ext read back: the same R_a" "assert abs(j['Ra'] - $ra_w) < 1e-12, (j['Ra'], $ra_w)"
done
if grep -q "^Atoms # sphere" "$WORK/rt.data" && grep -q " xlo xhi" "$WORK/rt.data"; then pass "base --out F.data is a LAMMPS data file"
else fail "base --out F.data is a LAMMPS data file" "no 'Atoms # sphere' or box line"; fi
if command -v lmp >/dev/null 2>&1; then
  printf 'units si\natom_style sphere\nboundary p f p\nread_data %s\n' "$WORK/rt.data" > "$WORK/in.read"
  if (cd "$WORK" && lmp -in in.read -log none >/dev/null 2>&1); then pass "LAMMPS read_data takes base --out F.data"
  else fail "LAMMPS read_data takes base --out F.data" "lmp refused it"; fi
fi
expect_input_error "base --out with an unknown extension (and the option that names the format)" \
  "--out|.data|--format" "$DEM3D" base --type hex --out "$WORK/b.txt"

# --- Nothing lost, nothing misleading -------------------------------------------

for d in "$DEM3D roughness --json" "$DEM3D bounds" "$DEM2D roughness"; do
  # shellcheck disable=SC2086
  $d > /dev/full 2>"$ERR"
  rc=$?
  if [ $rc -eq 1 ] && grep -q "standard output failed" "$ERR"; then pass "$d > /dev/full: exit 1, said so"
  else fail "$d > /dev/full" "exit $rc: $(head -c 200 "$ERR")"; fi
done
for dup in "box 0.05 0.05|box 0.06 0.05" "wall -0.01|wall -0.02" "critical arcs 0.5|critical arcs 0.6"; do
  IFS='|' read -r one two <<<"$dup"
  f=$(bad_file dup.csv "# $one\n# $two\n# box 0.05 0.05\nx,y,z,d\n${GOOD_ROWS}")
  [ "${one%% *}" = box ] && f=$(bad_file dup.csv "# $one\n# $two\nx,y,z,d\n${GOOD_ROWS}")
  expect_input_error "a repeated '# ${one%% *}' line" "dup.csv:2:|second '# ${one%% *}'|line 1" "$DEM3D" roughness --base "$f" --phi 1
done
expect_input_error "a negative seed is refused, not wrapped" "--seed|-1|negative" "$DEM3D" base --type layer --seed -1
expect_input_error "a negative seed in chute" "--seed|negative" "$DEM2D" chute --seed -1 --out "$WORK/negseed"
printf 'base-seed = -4\n' > "$WORK/neg.cfg"
expect_input_error "a negative seed in a --config file" "neg.cfg:1:|--base-seed|negative" "$DEM2D" chute --config "$WORK/neg.cfg" --print-config
# A bad --config line is named by file and line.
printf '# a comment\nphi = 1\ntheta = abc\n' > "$WORK/bad1.cfg"
expect_input_error "a bad value in a --config file: its line" "bad1.cfg:3:|theta|abc" "$DEM2D" chute --config "$WORK/bad1.cfg" --print-config
printf 'theta = 20\n\nfoo = 1\n' > "$WORK/bad2.cfg"
expect_input_error "an unknown key in a --config file: its line" "bad2.cfg:3:|foo" "$DEM2D" chute --config "$WORK/bad2.cfg" --print-config
printf 'theta = 20\nphi\n' > "$WORK/bad3.cfg"
expect_input_error "a line without '=' in a --config file" "bad3.cfg:2:|'phi'" "$DEM2D" chute --config "$WORK/bad3.cfg" --print-config
printf 'theta = 20\ntheta = 21\n' > "$WORK/bad4.cfg"
expect_input_error "a key twice in a --config file: the second line" "bad4.cfg:2:|more than once" "$DEM2D" chute --config "$WORK/bad4.cfg" --print-config
# Boost's option errors loop for ever on their own placeholders in a name or
# value ('%value%', '%original_token%'): found by fuzzing --config.
expect_input_error "a '%placeholder%' value on the command line ends (no hang)" "--theta|invalid" timeout 10 "$DEM3D" chute --theta '%value%' --out "$WORK/pct"
expect_input_error "a '%placeholder%' option name ends (no hang)" "unrecognised|original_token" timeout 10 "$DEM3D" chute '--%original_token%' --out "$WORK/pct"
expect_input_error "the fuzzer's hanging --config file ends, naming its line" "config_placeholder_hang.cfg:10:|mc-%original_token%" timeout 10 "$DEM3D" chute --base-type flat --config "$FIX/../fuzz/config_placeholder_hang.cfg" --print-config
expect_input_error "--phi 1e9: the box blamed on d_p, with its value" "narrower than 2.2 d_p|5e+06 m|--phi" "$DEM2D" chute --phi 1e9 --out "$WORK/bigphi"
f=$(bad_file outlier.csv "# box 0.05 0.05\nx,y,z,d\n${GOOD_ROWS}0.02,1000,0.02,0.005\n")
expect_input_error "a particle 1000 m above the base" "outlier.csv|above the rest of the base|particle 4" "$DEM3D" roughness --base "$f" --phi 1
f=$(bad_file below.csv "# box 0.05 0.05\nx,y,z,d\n${GOOD_ROWS}0.02,-1000,0.02,0.005\n")
expect_input_error "a particle 1000 m below the base" "below the rest" "$DEM3D" roughness --base "$f" --phi 1
f=$(bad_file twice.csv "# box 0.05 0.05\nx,y,z,d\n${GOOD_ROWS}0.006,0.0025,0.0025,0.005\n")
expect_input_error "a particle given twice" "twice.csv|particles 2 and 4|same place" "$DEM3D" roughness --base "$f" --phi 1
python3 -c "
print('# box 0.05 0.05'); print('x,y,z,d')
for i in range(200000): print('0.01,0.0025,0.01,0.005')" > "$WORK/copies.csv"
expect_input_error "200,000 copies of one sphere: refused at once" "particles 1 and 2|same place" "$DEM3D" roughness --base "$WORK/copies.csv" --phi 1
# A full disk: the VTK file is refused, not left truncated under its name.
mnt=$WORK/full
mkdir -p "$mnt"
if mount -t tmpfs -o size=64k tmpfs "$mnt" 2>/dev/null; then
  dd if=/dev/zero of="$mnt/fill" bs=1k count=60 2>/dev/null
  run "$DEM3D" base --type hex --vtk "$mnt/hex.vtp"
  if [ "$RC" -eq 1 ] && grep -q "writing the file failed" "$ERR" && [ ! -e "$mnt/hex.vtp" ] &&
     [ -z "$(ls "$mnt" | grep -v '^fill$')" ]; then pass "a full disk: the .vtp refused, nothing left"
  else fail "a full disk" "exit $RC; $(ls "$mnt")"; fi
  umount "$mnt"
else
  echo "SKIP: a full disk (cannot mount a small tmpfs here)"
fi
if id nobody >/dev/null 2>&1 && command -v runuser >/dev/null 2>&1; then
  mkdir -p "$WORK/ro" && chmod 555 "$WORK/ro" && chmod 755 "$WORK"
  runuser -u nobody -- "$DEM3D" roughness --vtk "$WORK/ro/x.vtp" >"$OUT" 2>"$ERR"
  if [ $? -eq 1 ] && grep -q "Permission denied" "$ERR"; then pass "a read-only folder: the cause named"
  else fail "a read-only folder" "$(head -c 300 "$ERR")"; fi
fi

# --- Special files ---------------------------------------------------------------
# A FIFO, a device or a directory is refused at once as an input (a FIFO's
# open() would block for ever) and as an output (the atomic rename would
# replace it by a regular file); a symbolic link is followed, its target
# replaced and the link kept.
mkdir -p "$WORK/special"
mkfifo "$WORK/special/fifo.csv"
expect_input_error "a FIFO as the base to read: refused, not waited on" "fifo.csv|FIFO" \
  timeout 20 "$DEM2D" roughness --base "$WORK/special/fifo.csv" --phi 1
expect_input_error "a FIFO as the base to write: refused" "fifo.csv|FIFO|nothing written" \
  "$DEM2D" base --type line --out "$WORK/special/fifo.csv"
[ -p "$WORK/special/fifo.csv" ] && pass "the FIFO is still a FIFO" || fail "the FIFO is still a FIFO" "replaced"
expect_input_error "a directory as --config: refused, not read as empty" "is a directory" \
  "$DEM2D" chute --config "$WORK/special" --out "$WORK/special/run"
mkdir -p "$WORK/special/dir.csv"
expect_input_error "a directory as the output file: refused" "dir.csv|directory" \
  "$DEM2D" base --type line --out "$WORK/special/dir.csv"
ln -s target.csv "$WORK/special/link.csv"
run "$DEM2D" base --type line --out "$WORK/special/link.csv"
if [ "$RC" -eq 0 ] && [ -L "$WORK/special/link.csv" ] && [ -s "$WORK/special/target.csv" ]; then
  pass "a symbolic link as the output: its target written, the link kept"
else fail "a symbolic link as the output" "rc $RC; $(ls -l "$WORK/special" | tr '\n' ' ')"; fi
if [ -c /dev/full ] && [ "$(id -u)" -eq 0 ]; then
  expect_input_error "a character device as the output (as root): refused" "character device" \
    "$DEM2D" base --type line --format csv --out /dev/full
  [ -c /dev/full ] && pass "/dev/full is still a device" || fail "/dev/full is still a device" "replaced"
fi

# --- Silent wrongs that are refused now -----------------------------------------
"$DEM2D" base --type line --out "$WORK/special/line.data" >/dev/null 2>&1
n_atoms=$(sed -n 's/^\([0-9]*\) atoms$/\1/p' "$WORK/special/line.data")
sed "s/^$n_atoms atoms$/$((n_atoms - 1)) atoms/" "$WORK/special/line.data" >"$WORK/special/fewer.data"
expect_input_error "a LAMMPS data file declaring fewer atoms than it holds: refused, as LAMMPS does" \
  "fewer.data:|more rows than the header" "$DEM2D" roughness --base "$WORK/special/fewer.data" --phi 1
sed "0,/^1 1 [0-9.e-]* /s//1 1 1e-310 /" "$WORK/special/line.data" >"$WORK/special/denormal.data"
expect_input_error "a diameter of 1e-310 m: refused, not R_a = nan" "denormal.data:|1e-310|outside 1e-9 to 1e3" \
  "$DEM2D" roughness --base "$WORK/special/denormal.data" --phi 1
expect_input_error "a stray word (an unquoted pattern expanded by the shell): refused, not dropped" \
  "unexpected argument 'b.dump'" "$DEM2D" roughness --base "$WORK/special/line.data" b.dump --phi 1

expect_input_error "base --type layer in a 10 m box: refused at once (it ran for hours)" "would hold about|particles" \
  timeout 20 "$DEM3D" base --type layer --box-x 10 --box-z 10 --out "$WORK/special/huge.csv"

# One base particle lifted 0.37 d: the base top becomes its, said in a warning naming it.
"$DEM2D" base --type line --eps 0.4 --out "$WORK/special/line04.csv" >/dev/null 2>&1
awk -F, 'BEGIN { OFS = "," } /^[0-9]/ && !done { $2 = $2 + 0.37 * 0.005; done = 1 } { print }' \
  "$WORK/special/line04.csv" >"$WORK/special/proud.csv"
expect_warning "a base particle standing 0.37 d proud: named in a warning, with its height" \
  "particle 1 in input order) 0.37 d above" "$DEM2D" roughness --base "$WORK/special/proud.csv" --phi 1

# A dump declaring 10^12 atoms: the truncation named, no bare bad_alloc.
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n999999999999\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.01\n' \
  >"$WORK/special/huge.dump"
expect_input_error "a dump declaring 10^12 atoms: the truncation named, not an allocation failure" \
  "huge.dump:|999999999999|truncated" "$DEM3D" roughness --base "$WORK/special/huge.dump" --phi 1

# Memory running out: the failure names what was being made, its size and
# what sets it (it was "out of memory: ... check the sizes"), exit 1, no output.
run bash -c 'ulimit -v 200000 && exec "$@"' sh "$DEM3D" base --type hex --box-x 0.45 --box-z 0.45 --d 0.0005 --phi 1 \
  --out "$WORK/special/oom.csv"
if [ "$RC" -ne 1 ]; then
  fail "out of memory: exit 1" "exit code $RC"
elif ! grep -q "out of memory making the triangulation of base layer 2 (936000 particles, about 0.281 GB): its size is set by the base" "$ERR"; then
  fail "out of memory: what, its size and what sets it" "$(head -c 300 "$ERR")"
elif [ -e "$WORK/special/oom.csv" ]; then
  fail "out of memory: no output" "oom.csv written"
else
  pass "out of memory: what was being made, its size and what sets it named, exit 1, no output"
fi

# --- Encodings -------------------------------------------------------------------
# A UTF-8 byte-order mark is skipped (it was quoted back as part of the first
# name); UTF-16 and line ends of CR alone are named.
{ printf '\xef\xbb\xbf'; cat "$WORK/special/line04.csv"; } >"$WORK/special/bom.csv"
expect_ok_stdout "a base CSV with a UTF-8 byte-order mark reads as without" "R_a = 0.7" \
  "$DEM2D" roughness --base "$WORK/special/bom.csv" --phi 1
python3 -c "import sys; open(sys.argv[2], 'wb').write(open(sys.argv[1]).read().encode('utf-16'))" \
  "$WORK/special/line04.csv" "$WORK/special/utf16.csv"
expect_input_error "a UTF-16 base file: named as such" "UTF-16" "$DEM2D" roughness --base "$WORK/special/utf16.csv" --phi 1
tr '\n' '\r' <"$WORK/special/line04.csv" >"$WORK/special/cr.csv"
expect_input_error "a base file with CR-only line ends: named as such" "CR alone" \
  "$DEM2D" roughness --base "$WORK/special/cr.csv" --phi 1
printf '\xef\xbb\xbftheta = 27\n' >"$WORK/special/bom.cfg"
expect_ok_stdout "a --config file with a byte-order mark: its first key read" "theta = 27" \
  "$DEM2D" chute --config "$WORK/special/bom.cfg" --print-config

# --- Help ----------------------------------------------------------------------

expect_ok_stdout "dem3d roughness --help" "--phi" "$DEM3D" roughness --help
expect_ok_stdout "dem3d bounds --help" "--phi-step" "$DEM3D" bounds --help
expect_ok_stdout "dem2d roughness --help" "--phi" "$DEM2D" roughness --help
expect_ok_stdout "dem2d bounds --help" "--phi-step" "$DEM2D" bounds --help
expect_ok_stdout "dem3d base --help" "--target-ra" "$DEM3D" base --help
expect_ok_stdout "dem2d base --help" "--delta" "$DEM2D" base --help

# --- Summary -------------------------------------------------------------------

echo
# A pour on a terminal says what it is doing (script gives the command a terminal).
if command -v script >/dev/null 2>&1; then
  script -qec "\"$DEM2D\" base --type poured --hb 1.0 --box-x 0.04 --out \"$WORK/poured_tty.csv\"" /dev/null > "$WORK/tty.out" 2>&1
  if grep -q "pouring the base" "$WORK/tty.out" && [ -s "$WORK/poured_tty.csv" ]; then
    pass "base --type poured on a terminal shows its progress"
  else fail "base --type poured progress" "$(tail -c 300 "$WORK/tty.out")"; fi
  "$DEM2D" base --type poured --hb 1.0 --box-x 0.04 --out "$WORK/poured_pipe.csv" 2>"$WORK/pipe.err" >/dev/null
  if ! grep -q "pouring" "$WORK/pipe.err"; then pass "base --type poured off a terminal: no progress lines"
  else fail "base --type poured progress in a pipe" "$(head -c 300 "$WORK/pipe.err")"; fi
fi

# Defaults in --help as written, not as Boost renders doubles (0.3, not 0.29999999999999999).
long_defaults=""
for exe in "$DEM2D" "$DEM3D"; do
  for cmd in roughness bounds base chute sweep analyze; do
    l=$("$exe" "$cmd" --help 2>/dev/null | grep -E "\(=[-0-9.e+]*[0-9]\.[0-9]{8,}" | head -n 1)
    [ -n "$l" ] && long_defaults+=" $(basename "$exe") $cmd:$l"
  done
done
if [ -z "$long_defaults" ]; then pass "--help shows defaults in their shortest form"
else fail "--help defaults" "$long_defaults"; fi

# A data directory that is not there: the error says where it came from.
out=$(DEM_DATA_DIR=/nonexistent "$DEM3D" roughness 2>&1); rc=$?
if [ $rc -ne 0 ] && echo "$out" | grep -q "/nonexistent/slip_thresholds.json: cannot open the slip-threshold file (the data directory, from \$DEM_DATA_DIR)"; then
  pass "a missing data directory named with its origin"
else fail "missing data directory" "rc=$rc $out"; fi
out=$(DEM_DATA_DIR=/nonexistent "$DEM3D" chute --set 4 --print-config 2>&1); rc=$?
if [ $rc -ne 0 ] && echo "$out" | grep -q "no presets of Table I there"; then pass "presets of a missing data directory"
else fail "presets of a missing data directory" "rc=$rc $out"; fi

echo "cli_test: $n_pass passed, $n_fail failed"
if [ "$n_fail" -ne 0 ]; then
  for name in "${failed[@]}"; do echo "  failed: $name"; done
  exit 1
fi
exit 0
