#!/usr/bin/env bash
# Command-line tests of `sipline` (registered one ctest per case in CMakeLists.txt):
#   cli_test.sh CASE SIPLINE DATA_DIR ROOT
# CASE runs in ROOT/CASE (emptied first); the plan_swing case leaves its output in
# ROOT/plan_swing/out for the cases that need a planned solution (ctest fixture "sip_swing").
# Checks exit codes (0 ok, 1 violated, 2 undecided, 3 not converged, 4 bad input) and that
# messages name the place (file:line, key, field). Needs bash, grep, sed and awk only.
set -u

case_name=$1
sipline=$2
data=$3
root=$4
work="$root/$case_name"
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
models="$(cd "$data/../../../models" && pwd)"
swing_solution="$root/plan_swing/out/solution.json"

status=0
fail() {
  echo "FAIL: $*" >&2
  echo "--- stdout of the last command:" >&2
  cat "$work/out.txt" >&2 2>/dev/null
  echo "--- stderr of the last command:" >&2
  cat "$work/err.txt" >&2 2>/dev/null
  status=1
}

# run CODES CMD...: runs CMD (stdout/stderr saved) and checks its exit code is one of CODES
# ("0", "1|2", ...).
run() {
  local want=$1
  shift
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  echo "\$ $* -> exit $got"
  if ! [[ "$got" =~ ^($want)$ ]]; then
    fail "'$*' exited $got, expected $want"
  fi
}
# expect_err / expect_out REGEX: the last command's stderr / stdout matches REGEX (grep -E).
expect_err() { grep -Eq -- "$1" "$work/err.txt" || fail "stderr does not match /$1/"; }
expect_out() { grep -Eq -- "$1" "$work/out.txt" || fail "stdout does not match /$1/"; }
# Plans examples/NAME.yaml into out/ with THREADS threads: converged, every entry proven.
plan_certified() {
  run 0 "$sipline" plan "$data/../../../examples/$1.yaml" --out out --threads "$2" --progress quiet
  expect_out "^status: converged_certified"
  expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
}
# examples/NAME.yaml edited by the sed expression EXPR into FILE (the models' path made absolute);
# fails unless FILE then contains CHECK.
edited_example() {
  local name=$1 expr=$2 file=$3 check=$4
  sed -e "s#\.\./models/#$models/#" -e "$expr" "$data/../../../examples/$name.yaml" >"$file"
  grep -q "$check" "$file" || fail "could not edit examples/$name.yaml ($check)"
}
# `sipline certify` re-proves out/solution.json.
recertify() {
  run 0 "$sipline" certify out/solution.json
  expect_out "0 violated, 0 undecided"
}

# A small valid problem (planar arm) written to $work/NAME with extra YAML lines appended; the
# URDF path is absolute so that the file can live in the work directory.
write_problem() {
  local name=$1
  shift
  {
    echo "robot:"
    echo "  urdf: $models/planar_2link.urdf"
    echo "  root: base"
    echo "spline: {order: 5, control_points: 8}"
    echo "duration: {min: 0.5, max: 2.0, initial: 1.0}"
    for line in "$@"; do echo "$line"; done
  } >"$work/$name"
}

# tamper_cp IN OUT ROW COL VALUE: the solution IN with control point (ROW, COL) set to VALUE.
tamper_cp() {
  awk -v R="$3" -v C="$4" -v V="$5" '
    /"control_points": \[/ { in_cp = 1; row = -1; print; next }
    in_cp && /^    \[$/ { row++; col = -1; print; next }
    in_cp && /^      [-0-9]/ {
      col++
      if (row == R && col == C) { comma = ($0 ~ /,$/) ? "," : ""; print "      " V comma; next }
    }
    in_cp && /^  \],?$/ { in_cp = 0 }
    { print }' "$1" >"$2"
  cmp -s "$1" "$2" && fail "tamper_cp changed nothing in $1"
}

# set_field IN OUT KEY VALUE: a top-level "KEY": value line of IN replaced.
set_field() {
  sed -E "s|^  \"$3\": [^,]*(,?)$|  \"$3\": $4\1|" "$1" >"$2"
  cmp -s "$1" "$2" && fail "set_field changed nothing in $1"
}

need_swing() {
  if [ ! -f "$swing_solution" ]; then
    echo "FAIL: $swing_solution missing (the plan_swing case must run first)" >&2
    exit 1
  fi
}

case "$case_name" in
  help)
    run 0 "$sipline" --help
    expect_out "plan"
    expect_out "certify"
    for sub in plan certify evaluate models plot; do
      run 0 "$sipline" "$sub" --help
      expect_out "Usage"
    done
    run 4 "$sipline"
    run 4 "$sipline" frobnicate
    ;;

  unknown_key)
    write_problem p.yaml "constraints:" "  torque_limits: {scale: 0.5}" "frobnicate: 3"
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:8:1: key 'frobnicate': unknown key"
    write_problem q.yaml "constraints:" "  contact:" "    frame: base" "    frictoin: 0.3"
    run 4 "$sipline" plan q.yaml --out out
    expect_err "q\.yaml:9:5: key 'constraints\.contact\.frictoin': unknown key"
    ;;

  wrong_type)
    write_problem p.yaml "boundary: {rest_at_start: maybe}"
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:6:[0-9]+: key 'boundary\.rest_at_start': expected true or false, got 'maybe'"
    write_problem q.yaml "constraints:" "  hold_pose: {frame: tip}"
    run 4 "$sipline" evaluate q.yaml
    expect_err "q\.yaml:7:[0-9]+: key 'constraints\.hold_pose': expected a list"
    ;;

  nan_value)
    write_problem p.yaml "constraints:" "  torque_change: {max: .nan}"
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:7:[0-9]+: key 'constraints\.torque_change\.max': NaN is not allowed"
    ;;

  missing_urdf)
    printf 'robot:\n  urdf: no_such_robot.urdf\n  root: base\n' >p.yaml
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:[0-9]+:[0-9]+: key 'robot\."
    expect_err "no_such_robot\.urdf: cannot open"
    ;;

  malformed_urdf)
    printf '<robot name="r">\n  <link name="base">\n</robot>\n' >broken.urdf
    printf 'robot:\n  urdf: broken.urdf\n  root: base\n' >p.yaml
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:[0-9]+:[0-9]+: key 'robot\."
    expect_err "broken\.urdf: .*line 3"
    ;;

  unknown_root)
    printf 'robot:\n  urdf: %s/planar_2link.urdf\n  root: shoulder\n' "$models" >p.yaml
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:3:[0-9]+: key 'robot\.root'"
    expect_err "shoulder"
    ;;

  unknown_joint)
    write_problem p.yaml "boundary:" "  start_posture: {joint1: 0.1, elbow: 0.2}"
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:7:[0-9]+: key 'boundary\.start_posture\.elbow': unknown joint 'elbow'"
    ;;

  unknown_geometry_link)
    # A link of collisions.geometry that the URDF lacks is an error at its key even when no pair
    # uses the geometry yet.
    write_problem geo.yaml "collisions:" "  geometry:" "    - link: link9" \
      "      spheres: [{centre: [0, 0, 0], radius: 0.1}]"
    run 4 "$sipline" evaluate geo.yaml
    expect_err "geo\.yaml:8:13: key 'collisions\.geometry\[0\]\.link': unknown link 'link9'"
    ;;

  unknown_frame)
    write_problem p.yaml "constraints:" "  hold_pose:" "    - frame: hand"
    run 4 "$sipline" evaluate p.yaml
    expect_err "p\.yaml:8:[0-9]+: key 'constraints\.hold_pose\[0\]\.frame': unknown frame 'hand'"
    ;;

  bad_options)
    good="$data/planar_swing.yaml"
    run 4 "$sipline" evaluate "$good" --order 7
    expect_err "--order"
    run 4 "$sipline" plan "$good" --order 7 --out out
    expect_err "--order"
    run 4 "$sipline" evaluate "$good" --method magic
    expect_err "--method.*'magic'"
    run 4 "$sipline" plan "$good" --method magic --out out
    expect_err "--method.*'magic'"
    run 4 "$sipline" plan "$good" --method interval --out out
    expect_err "--method"
    run 4 "$sipline" evaluate "$good" --remainder sloppy
    expect_err "--remainder.*'sloppy'"
    run 4 "$sipline" plan "$good" --progress loud --out out
    expect_err "progress"
    run 4 "$sipline" evaluate "$work/no_such_problem.yaml"
    expect_err "no_such_problem\.yaml"
    ;;

  missing_solution)
    run 4 "$sipline" certify "$work/no_such_solution.json"
    expect_err "no_such_solution\.json"
    run 4 "$sipline" evaluate "$data/planar_swing.yaml" --solution "$work/no_such_solution.json"
    expect_err "no_such_solution\.json"
    ;;

  malformed_solution)
    printf '{"format": "sipline-solution/1", "problem": ' >broken.json
    run 4 "$sipline" certify broken.json
    expect_err "broken\.json: malformed JSON"
    printf '{"format": "sipline-solution/1"}\n' >incomplete.json
    run 4 "$sipline" certify incomplete.json
    expect_err "incomplete\.json: missing field 'problem'"
    ;;

  plan_swing)
    # Sets up the fixture: out/ holds the planned swing for the cases below.
    run 0 "$sipline" plan "$data/planar_swing.yaml" --out out --progress json
    expect_out "^status: converged_certified"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    expect_err '^\{.*"outer":1[,}]'
    for f in solution.json certificate.json trajectory.csv models.json; do
      [ -s "out/$f" ] || fail "plan did not write out/$f"
    done
    grep -q '"all_proven": true' out/certificate.json || fail "certificate.json is not all_proven"
    grep -q '"format": "sipline-solution/1"' out/solution.json || fail "solution.json has no format"
    [ "$(wc -l <out/trajectory.csv)" -eq 402 ] || fail "trajectory.csv should have a header and 401 samples"
    head -1 out/trajectory.csv | grep -q '^t,q:joint1,q:joint2,' || fail "trajectory.csv header"
    ;;

  plan_kick)
    # The paper's experiment end to end (label e2e: Release only, about 20-60 s on 2 cores):
    # examples/kick.yaml plans to convergence and every constraint is certified, the held hand
    # pose and the kicking foot's impact velocity included; the solution re-certifies.
    run 0 "$sipline" plan "$data/../../../examples/kick.yaml" --out out --threads 2 --progress quiet
    expect_out "^status: converged_certified"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    grep -q '"all_proven": true' out/certificate.json || fail "kick certificate.json is not all_proven"
    for kind in instant_velocity hold_position hold_rotation torque torque_change friction zmp_x_min; do
      grep -q "\"kind\": \"$kind\"" out/certificate.json || fail "kick certificate has no $kind entry"
    done
    run 0 "$sipline" certify out/solution.json --out "$work/recertified.json" --threads 2
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    ;;

  plan_kick_payload)
    # examples/kick_payload.yaml: the kick robust to the held ball's mass (0.1-1.0 kg), planned at
    # both ends of the range and certified for the whole range (label e2e). The certificate
    # records the box; every payload-dependent entry names its worst corner; certify --at
    # re-proves one payload, and a value outside the range is bad input (exit 4).
    run 0 "$sipline" plan "$data/../../../examples/kick_payload.yaml" --out out --threads 2 \
      --progress quiet
    expect_out "^status: converged_certified"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided .*2 corners of 1 uncertain parameter"
    python3 - out <<'PY' || fail "the payload certificate does not record its box or corners"
import json, sys
c = json.load(open(sys.argv[1] + "/certificate.json"))
u = c["uncertain"]
assert u["corners"] == 2 and u["parameters"][0]["name"] == "payload[r_hand].mass", u
assert u["parameters"][0]["range"] == [0.1, 1.0], u
torques = [e for e in c["entries"] if e["kind"] == "torque"]
assert torques and all(e["corner"].startswith("payload[r_hand].mass=") for e in torques)
assert all(e["status"] == "proven" for e in c["entries"])
assert not any("corner" in e for e in c["entries"] if e["kind"] == "hold_position")
PY
    run 0 "$sipline" certify out/solution.json --out "$work/at.json" --threads 2 \
      --at "payload[r_hand].mass=0.25"
    expect_out "1 corner of 1 uncertain parameter"
    run 4 "$sipline" certify out/solution.json --out "$work/bad.json" --at "payload[r_hand].mass=3"
    expect_err "--at: payload\[r_hand\].mass = 3 is outside its range \[0.1, 1\]"
    ;;

  plan_kick_payload_box)
    # examples/kick_payload_box.yaml: the ball's mass in 0.1-1.0 kg and its centre anywhere in a
    # box of the hand (label e2e): planned for the nominal ball, certified for the mass range and
    # the whole box. The certificate lists the box's axes and its method; certify --at re-proves
    # one offset, and an offset outside the box is bad input (exit 4).
    run 0 "$sipline" plan "$data/../../../examples/kick_payload_box.yaml" --out out --threads 2 \
      --progress quiet
    expect_out "^status: converged_certified"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided .*2 corners of 4 uncertain parameters"
    python3 - out <<'PY' || fail "the offset-box certificate does not record its box"
import json, sys
c = json.load(open(sys.argv[1] + "/certificate.json"))
u = c["uncertain"]
assert u["method"] == "corners+taylor_model_n" and u["corners"] == 2, u
names = [p["name"] for p in u["parameters"]]
assert names == ["payload[r_hand].mass", "payload[r_hand].offset.x", "payload[r_hand].offset.y",
                 "payload[r_hand].offset.z"], names
assert u["parameters"][3]["range"] == [-0.08, 0.0], u
assert all(e["status"] == "proven" for e in c["entries"])
PY
    run 0 "$sipline" certify out/solution.json --out "$work/at.json" --threads 2 \
      --at "payload[r_hand].offset.z=-0.08, payload[r_hand].mass=1"
    expect_out "1 corner of 4 uncertain parameters"
    run 4 "$sipline" certify out/solution.json --out "$work/bad.json" --at "payload[r_hand].offset.x=0.05"
    expect_err "--at: payload\[r_hand\].offset.x = 0.05 is outside its range \[-0.03, 0.03\]"
    ;;

  plan_kick_jacobians)
    # The kick planned with the analytic Jacobians (the default, auto) and with Jets: the same
    # certified plan (label e2e). The Jacobians agree to rounding, so the iterations may differ
    # by a few (within 10 %); the cost agrees to 1e-6 relative, the certificate is all proven.
    for j in analytic jet; do
      run 0 "$sipline" plan "$data/../../../examples/kick.yaml" --out "$j" --threads 2 \
        --progress quiet --jacobian "$j"
      expect_out "^status: converged_certified"
      expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    done
    python3 - analytic/solution.json jet/solution.json <<'PY' || fail "the two plans differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["options"]["jacobian"] == "analytic" and b["options"]["jacobian"] == "jet"
assert a["solver"]["outer_iterations"] == b["solver"]["outer_iterations"], (a["solver"], b["solver"])
ia, ib = a["solver"]["inner_iterations"], b["solver"]["inner_iterations"]
assert abs(ia - ib) <= max(3, ib // 10), (ia, ib)
assert abs(a["objective"] - b["objective"]) <= 1e-6 * abs(b["objective"]), (a["objective"], b["objective"])
assert abs(a["duration"] - b["duration"]) <= 1e-6 * b["duration"], (a["duration"], b["duration"])
PY
    ;;

  plan_kick_paper)
    # The paper's parameterisation (label e2e): start and end postures free, rest conditions
    # only (301 variables, checked in problem_test.cpp); plans to convergence and every
    # constraint is certified.
    plan_certified kick_paper 2
    ;;

  plan_kick_fast)
    # The harder kick (label e2e): examples/kick_fast.yaml, the swing foot at 1 m/s forward at
    # impact, free postures and self-collision rows between the legs. Plans to convergence with
    # every entry proven; the certificate's impact velocity lies within its 1e-3 m/s of 1 m/s and
    # its clearance entries are all proven; every torque sample of trajectory.csv lies inside the
    # certificate's enclosure of its interval, and the kicking sole stays above the ground.
    plan_certified kick_fast 1
    python3 - out/certificate.json out/trajectory.csv <<'PY' || fail "the fast kick's certificate or samples"
import csv, json, sys
entries = json.load(open(sys.argv[1]))["entries"]
impact = [e for e in entries if e["constraint"] == "velocity[l_sole].x"]
assert len(impact) == 1 and impact[0]["status"] == "proven", impact
lo, hi = impact[0]["enclosure"]
assert 0.999 <= lo <= hi <= 1.001, impact[0]
clearance = [e for e in entries if e["kind"] == "clearance"]
assert clearance and all(e["status"] == "proven" for e in clearance), len(clearance)
rows = list(csv.DictReader(open(sys.argv[2])))
assert min(float(r["z:l_sole"]) for r in rows) >= 0.0
checked = 0
for e in (e for e in entries if e["kind"] == "torque"):
    joint = e["constraint"][len("torque["):-1]
    (t0, t1), (a, b) = e["t"], e["enclosure"]
    for r in rows:
        t, v = float(r["t"]), float(r["tau:" + joint])
        if t0 <= t <= t1:
            slack = 1e-9 * max(1.0, abs(v))  # the samples' own double rounding
            assert a - slack <= v <= b + slack, (e["constraint"], t, v, a, b)
            checked += 1
assert checked >= 30 * 400, checked
PY
    ;;

  plan_reach_around)
    # Collision avoidance end to end (label e2e): examples/reach_around.yaml plans the hand round
    # the pole and every clearance is certified; planned on a 10-instant grid instead, the hand
    # cuts through the pole between instants and the certificate says so (violated clearance
    # entries with a witness).
    plan_certified reach_around 2
    grep -q '"kind": "clearance"' out/certificate.json || fail "no clearance entry in the certificate"
    # The grid plan with the cubic line search (docs/reproduction.md's figures: with the default
    # bisection the 10-instant grid plan takes another path, which happens to pass the pole).
    edited_example reach_around 's/^solver: {\(.*\)}$/solver: {\1, line_search: cubic}/' \
      reach_cubic.yaml "line_search: cubic"
    run 1 "$sipline" plan reach_cubic.yaml --method grid \
      --grid-points 10 --out grid10 --threads 2 --progress quiet
    expect_out "^status: converged_not_certified"
    python3 - grid10/certificate.json <<'PY' || fail "the grid plan's certificate has no violated clearance"
import json, sys
c = json.load(open(sys.argv[1]))
bad = [e for e in c["entries"] if e["kind"] == "clearance" and e["status"] == "violated"]
assert bad and all(e["witness"]["value"] < 0 for e in bad), bad
# The deepest sample's true gap: below the pair's 2 cm clearance, depth = 0.02 - gap.
w = [e["witness"] for e in bad]
assert all(x["gap"] < 0.02 and abs(x["depth"] - (0.02 - x["gap"])) < 1e-12 for x in w), w
assert all(x["penetration"] == max(0.0, -x["gap"]) for x in w), w
PY
    ;;

  plan_arm7_continuation)
    # Continuation (label e2e): data/arm7_reach_stall.yaml's Taylor solve stalls at the penalty
    # cap with only a point row unproven (the target, an at_instants row, 3 cm short), so the
    # plan refines nothing: it stops that solve early (the violation no longer falls), solves
    # with the grid method from the same start, and certifies that motion: converged_certified,
    # the solves in solution.json, each at 1 interval per knot span.
    run 0 "$sipline" plan "$data/arm7_reach_stall.yaml" --out out --threads 2
    expect_out "^status: converged_certified"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    expect_err "^continue: not_converged .* a grid solve from the start"
    python3 - out/solution.json <<'PY' || fail "solution.json's solves do not show the continuation"
import json, sys
s = json.load(open(sys.argv[1]))["solver"]["solves"]
assert [f["method"] for f in s[:2]] == ["taylor", "grid"], s
assert all(f["subdivisions"] == 1 for f in s), s
assert s[0]["status"] == "not_converged" and s[0]["outer_iterations"] < 30, s[0]
PY
    ;;

  plan_free_base_squat)
    # A free base end to end (label e2e): the squat on both feet with the pelvis floating
    # (data/free_base_squat.yaml) plans and certifies with the defaults; the six base
    # coordinates come first, the feet's sampled normal forces carry the weight at rest, and
    # the pelvis is 10 cm down at mid-duration.
    run 0 "$sipline" inspect "$data/free_base_squat.yaml"
    expect_out "free base: coordinates base_x"
    run 0 "$sipline" plan "$data/free_base_squat.yaml" --out out --threads 2 --progress quiet
    expect_out "^status: converged_certified"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    python3 - out <<'PY' || fail "the free-base squat's wrenches or pelvis are off"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/trajectory.csv")))
s = json.load(open(sys.argv[1] + "/solution.json"))
assert s["joints"][:6] == ["base_x", "base_y", "base_z", "base_yaw", "base_pitch", "base_roll"], s["joints"][:6]
mg = 58.0 * 9.81
for r in (rows[0], rows[-1]):  # at rest: the feet carry the weight
    fz = float(r["w:r_sole.Fz"]) + float(r["w:l_sole.Fz"])
    assert abs(fz - mg) < 1e-6 * mg, (r["t"], fz)
z0 = float(rows[0]["q:base_z"])
assert min(float(r["q:base_z"]) for r in rows) < z0 - 0.10, z0
PY
    ;;
  plan_g1_squat)
    # The G1-like biped (models/g1_like.urdf, label e2e): it loads (35 moving joints, 8 of them
    # mimic finger joints, 34.5 kg), and a squat on it with the default solver settings
    # (data/g1_squat.yaml) plans and certifies, the mimic joints' rows proven with the rest.
    run 0 "$sipline" inspect "$models/g1_like.urdf"
    expect_out "35 moving joints"
    expect_out "total mass 34.5 kg"
    expect_out "mimic left_hand_index_1_joint"
    run 0 "$sipline" inspect "$data/g1_squat.yaml"
    expect_out "right_sole"
    run 0 "$sipline" plan "$data/g1_squat.yaml" --out out --threads 2 --progress quiet
    expect_out "^status: converged_certified"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    python3 - out <<'PY' || fail "the G1 squat's certificate lacks the mimic joints' rows"
import json, sys
c = json.load(open(sys.argv[1] + "/certificate.json"))
names = {e["constraint"] for e in c["entries"]}
for n in ("position[left_hand_index_1_joint]", "velocity[right_hand_thumb_1_joint]",
          "torque[left_hand_middle_1_joint]", "position[pelvis].z"):
    assert any(x.startswith(n) for x in names), n
PY
    ;;

  plan_squat)
    # Several contacts end to end (label e2e): examples/squat.yaml, a squat on both feet (the left
    # sole an extra planar contact held all along), plans and certifies; the certificate lists
    # both feet's rows, all proven, the pelvis lowered by at least 10 cm at mid-duration, and
    # `sipline certify` re-proves the file.
    plan_certified squat 2
    python3 - out <<'PY' || fail "the squat's certificate lacks a contact's rows or the pelvis is not 10 cm down"
import collections, csv, json, sys
c = json.load(open(sys.argv[1] + "/certificate.json"))
kinds = collections.Counter(e["kind"] for e in c["entries"])
for k in ("contact_position", "contact_rotation", "contact_friction", "contact_normal_force",
          "contact_cop", "contact_torsion", "friction", "normal_force", "zmp_x_min", "zmp_y_max",
          "torsion"):
    assert kinds[k] > 0, (k, kinds)
assert all(e["status"] == "proven" for e in c["entries"])
# Every interval has the left sole's rows (window [0, 1]): 3 + 9 + 1 + 1 + 4 + 12 per interval,
# and the root's 12 torsion rows.
n = kinds["friction"]
assert kinds["contact_position"] == 3 * n and kinds["contact_cop"] == 4 * n, kinds
assert kinds["contact_torsion"] == 12 * n and kinds["torsion"] == 12 * n, kinds
# cop_margin 0.01: the sampled ZMP and the left sole's CoP stay 1 cm inside the soles.
rows = list(csv.DictReader(open(sys.argv[1] + "/trajectory.csv")))
for r in rows:
    px, py = float(r["zmp_x"]), float(r["zmp_y"])
    assert -0.07 - 1e-9 <= px <= 0.11 + 1e-9 and abs(py) <= 0.05 + 1e-9, (r["t"], px, py)
    fz = float(r["w:l_sole.Fz"])
    lx, ly = -float(r["w:l_sole.My"]) / fz, float(r["w:l_sole.Mx"]) / fz
    assert -0.07 - 1e-9 <= lx <= 0.11 + 1e-9 and abs(ly) <= 0.05 + 1e-9, (r["t"], lx, ly)
body = [e for e in c["entries"] if e["constraint"] == "position[BODY].z"]
assert len(body) == 1 and body[0]["enclosure"][1] <= 0.678 - 0.10, body
# Both feet carry weight all along (the samples: > 50 N each).
rows = list(csv.DictReader(open(sys.argv[1] + "/trajectory.csv")))
assert min(float(r["Fz"]) for r in rows) > 50 and min(float(r["w:l_sole.Fz"]) for r in rows) > 50
PY
    recertify
    ;;

  plan_step)
    # A step end to end (label e2e): examples/step.yaml, double support -> single support on the
    # right foot -> double support with the left sole landed at its target 17 cm ahead, planned
    # from standing still in one run; every contact's rows proven, the left sole's only in its
    # two windows, the swing foot 5 cm up at mid-swing, and `sipline certify` re-proves the file.
    plan_certified step 2
    python3 - out <<'PY' || fail "the step's certificate lacks a window's rows or the swing foot is low"
import json, sys
c = json.load(open(sys.argv[1] + "/certificate.json"))
assert all(e["status"] == "proven" for e in c["entries"])
lift = {e["interval"] for e in c["entries"] if e["kind"] == "contact_position" and "@0]" in e["constraint"]}
land = {e["interval"] for e in c["entries"] if e["kind"] == "contact_position" and "@0.7]" in e["constraint"]}
# Ten intervals: the windows [0, 0.3] and [0.7, 1] snapped to knots, nothing in single support.
assert lift == {0, 1, 2} and land == {7, 8, 9}, (lift, land)
for e in c["entries"]:
    if e["kind"] == "contact_position":
        assert -0.005 <= e["enclosure"][0] and e["enclosure"][1] <= 0.005, e
up = [e for e in c["entries"] if e["constraint"] == "position[l_sole].z"]
assert len(up) == 1 and up[0]["enclosure"][0] >= 0.03, up
PY
    recertify
    # The page's rows of the touch-down window [0.7 T, T]: sampled only there ("nan" before),
    # their worst instant inside it, and the unit of their kind.
    printf '<html><script>const data = @SIPLINE_VIEW_DATA@;</script></html>\n' >bundle.html
    run 0 "$sipline" view out --bundle bundle.html
    python3 - out/view.html <<'PY' || fail "a touch-down row of the page is sampled or worst outside its window"
import json, re, sys
d = json.loads(re.search(r"const data = (.*);</script>", open(sys.argv[1]).read(), re.S).group(1))
T = d["times"][-1]
late = [r for r in d["rows"] if "[l_sole@0.7]" in r["name"]]
assert late, [r["name"] for r in d["rows"]][:20]
unit = {"contact_position": "m", "contact_rotation": "1", "contact_friction": "N\u00b2",
        "contact_normal_force": "N", "contact_cop": "N m", "contact_friction_pyramid": "N",
        "contact_torsion": "N m"}
assert {"contact_position", "contact_cop"} <= {r["kind"] for r in late}, {r["kind"] for r in late}
for r in late:
    assert r["unit"] == unit[r["kind"]], (r["name"], r["kind"], r["unit"])
    assert 0.7 * T - 1e-9 <= r["worst_t"] <= T + 1e-9, (r["name"], r["worst_t"], T)
    for t, v in zip(d["times"], r["values"]):
        assert (v == "nan") == (t < 0.7 * T - 1e-9), (r["name"], t, v)
PY
    ;;

  plan_lean_unrefined)
    # Honest statuses (label e2e): the lean without refinement (evaluation.max_subdivisions: 1)
    # stops at the penalty cap with its enclosures missed but the motion's own samples giving no
    # evidence of a conflict: not_converged (not infeasible), exit 3, a hint naming the budget.
    edited_example lean_reach 's/^  remainder: rigorous$/  remainder: rigorous\n  max_subdivisions: 1/' \
      lean1.yaml "max_subdivisions: 1"
    run 3 "$sipline" plan lean1.yaml --out out --threads 2 --progress quiet
    expect_out "^status: not_converged"
    # Its first solve diverges (the violation grows from 0.04 to 1.1): no evidence of a conflict.
    expect_out "^hint: .*enclosures (are|may be) loose on 1 interval per knot span; allow more \(evaluation.max_subdivisions\)"
    expect_out "objective = [0-9]"
    grep -q '"status": "not_converged"' out/solution.json || fail "solution.json status"
    ;;

  plan_lean_reach)
    # A hand contact end to end (label e2e): examples/lean_reach.yaml, both feet down and the left
    # hand leaning on a table (a planar contact all along) while the right hand reaches a point
    # 1.2 m ahead, beyond the standing reach. It plans and certifies; the certificate lists the
    # three contacts' rows (the root's, the left sole's, the hand's), all proven; the table
    # carries the lean at the reach (its normal force well above its 20 N minimum); `sipline
    # certify` re-proves the file and `sipline plot` draws each contact.
    plan_certified lean_reach 2
    python3 - out <<'PY' || fail "the lean's certificate lacks a contact's rows or the table carries no lean"
import collections, csv, json, sys
c = json.load(open(sys.argv[1] + "/certificate.json"))
assert all(e["status"] == "proven" for e in c["entries"])
n = sum(1 for e in c["entries"] if e["kind"] == "friction")
assert n > 0
for frame in ("l_sole", "l_hand"):
    kinds = collections.Counter(e["kind"] for e in c["entries"] if "[%s]" % frame in e["constraint"])
    assert kinds["contact_position"] == 3 * n and kinds["contact_rotation"] == 9 * n, (frame, kinds)
    assert kinds["contact_friction"] == n and kinds["contact_normal_force"] == n, (frame, kinds)
    assert kinds["contact_cop"] == 4 * n, (frame, kinds)
reach = [e for e in c["entries"] if e["constraint"] == "position[r_hand].x"]
assert len(reach) == 1 and reach[0]["enclosure"][0] >= 1.18, reach
rows = list(csv.DictReader(open(sys.argv[1] + "/trajectory.csv")))
mid = min(rows, key=lambda r: abs(float(r["t"]) - float(rows[-1]["t"]) / 2))
assert float(mid["w:l_hand.Fz"]) > 100.0, mid["w:l_hand.Fz"]
assert min(float(r["w:l_hand.Fz"]) for r in rows) > 20.0
# Without solver tuning, one interval per knot span leaves the ZMP rows' enclosures loose (the
# solve stops at the penalty cap, not_converged: the motion's samples give no evidence of a
# conflict); the refined solve on 2 intervals per span certifies (docs/method.md, "Refinement").
s = json.load(open(sys.argv[1] + "/solution.json"))
solves = s["solver"]["solves"]
assert [f["subdivisions"] for f in solves] == [1, 2], solves
assert solves[0]["status"] == "not_converged" and solves[1]["status"] == "converged_certified", solves
assert solves[0]["sampled_violation"] <= 1.0 < solves[0]["max_violation"], solves
assert s["solver"]["subdivisions"] == 2 and "hint" not in s, s["solver"]
PY
    expect_out "^refinement: 2 solves, the optimiser's rows on 2 intervals per knot span"
    recertify
    "$sipline" plot out --out plots > plot.log 2>&1
    if grep -q "matplotlib is not available" plot.log; then
      echo "SKIP plot: matplotlib is not installed"
    else
      for f in contacts.png stick_figure.png; do
        [ -s "plots/$f" ] || { cat plot.log; fail "sipline plot wrote no plots/$f"; }
      done
    fi
    ;;

  plan_kick_selfcollide)
    # examples/kick_selfcollide.yaml: the kick with self-collision rows between the swing foot and
    # shin and the support leg, planned and certified; every clearance entry proven, the swing
    # foot's least gap to the support leg within the trajectory (label e2e).
    plan_certified kick_selfcollide 2
    python3 - out <<'PY' || fail "the self-collision rows are not all proven, or no gap column"
import csv, json, sys
c = json.load(open(sys.argv[1] + "/certificate.json"))
cl = [e for e in c["entries"] if e["kind"] == "clearance"]
assert len(cl) == 370 and all(e["status"] == "proven" for e in cl), len(cl)
rows = list(csv.DictReader(open(sys.argv[1] + "/trajectory.csv")))
gap = min(float(r["gap:LLEG_LINK5|RLEG_LINK3"]) for r in rows)
assert 0.01 <= gap, gap
coll = json.load(open(sys.argv[1] + "/collisions.json"))
assert len(coll["pairs"]) == 3 and len(coll["spheres"]) == 14, coll
PY
    ;;

  plan_kick_infeasible)
    # The kick with torque limits at 5 % of the URDF's (below the standing posture's gravity
    # torques): the infeasible status, the binding torque rows named, exit 3, in bounded time
    # (the penalty reaches its cap in about ten outer iterations).
    edited_example kick 's/torque_limits: {scale: 1.0}/torque_limits: {scale: 0.05}/' \
      kick_weak.yaml "scale: 0.05"
    run 3 "$sipline" plan kick_weak.yaml --out out --threads 2 --progress quiet
    expect_out "^status: infeasible"
    expect_out "worst: torque\[RLEG_JOINT"
    grep -q '"status": "infeasible"' out/solution.json || fail "solution.json status"
    ;;

  certify_solution)
    need_swing
    run 0 "$sipline" certify "$swing_solution" --out "$work/certificate.json" --threads 2
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    grep -q '"all_proven": true' "$work/certificate.json" || fail "certificate.json is not all_proven"
    run 0 "$sipline" certify "$swing_solution" --out "$work/certificate5.json" --order 5 --max-depth 8
    run 0 "$sipline" evaluate "$data/planar_swing.yaml" --solution "$swing_solution" --method grid --grid-points 50
    expect_out "torque\[joint2\]"
    run 0 "$sipline" models "$swing_solution" --row "torque[joint2]" --out "$work/models.json"
    grep -q '"row": "torque\[joint2\]"' "$work/models.json" || fail "models.json row"
    run 4 "$sipline" models "$swing_solution" --row "torque[elbow]" --out "$work/models.json"
    expect_err "torque\[elbow\]"
    ;;

  plan_start)
    # plan --start SOLUTION: the swing planned again from its own certified solution converges
    # and certifies; a start of the wrong layout or outside the bounds is bad input (exit 4)
    # naming the flag and the file.
    need_swing
    run 0 "$sipline" plan "$data/planar_swing.yaml" --out out --progress quiet --start "$swing_solution"
    expect_out "^status: converged_certified"
    sed -e 's/"duration": [0-9.eE+-]*/"duration": 99.0/' "$swing_solution" >slow.json
    run 4 "$sipline" plan "$data/planar_swing.yaml" --out out2 --progress quiet --start slow.json
    expect_err "--start slow.json: decision variable [0-9]+ \(99\) is outside this problem's bounds .*the duration T"
    run 4 "$sipline" plan "$data/arm7_reach.yaml" --out out3 --progress quiet --start "$swing_solution"
    expect_err "--start .*solution.json: "
    ;;

  tampered_solution)
    need_swing
    # Five times faster: torques and velocities far past their limits.
    set_field "$swing_solution" fast.json duration 0.6
    run "1|2" "$sipline" certify fast.json --out "$work/c1.json"
    expect_out "(violated|undecided) (torque|velocity|acceleration)"
    # An interior control point of joint 2 swung far out: the torque limit breaks.
    tamper_cp "$swing_solution" swung.json 1 4 2.5
    run "1|2" "$sipline" certify swung.json --out "$work/c2.json"
    expect_out "violated torque\[joint2\]"
    grep -q '"witness"' "$work/c2.json" || fail "a violated entry without witness"
    # A fixed column (the start posture) edited: not the problem's motion at all.
    tamper_cp "$swing_solution" moved_start.json 0 0 -1.0
    run 4 "$sipline" certify moved_start.json --out "$work/c3.json"
    expect_err "column 0 must equal the fixed"
    ;;

  solution_wrong_size)
    need_swing
    hash=$(sed -nE 's/^    "hash": "([0-9a-f]+)".*/\1/p' "$swing_solution")
    [ -n "$hash" ] || fail "no hash in $swing_solution"
    # Three joints for a two-joint robot (the problem's hash is right, so the size is the error).
    cat >three.json <<EOF
{"format": "sipline-solution/1",
 "problem": {"file": "$data/planar_swing.yaml", "hash": "$hash"},
 "control_points": [[-1.2, -1.2, -1.2, 0, 0, 0.3, 0.3, 0.3], [0, 0, 0, 0, 0, 0.6, 0.6, 0.6], [0, 0, 0, 0, 0, 0, 0, 0]],
 "duration": 2.0}
EOF
    run 4 "$sipline" certify three.json --out "$work/c.json"
    expect_err "control-point matrix size: expected 2 x 8 .*got 3 x 8"
    expect_err "three\.json"
    run 4 "$sipline" evaluate "$data/planar_swing.yaml" --solution three.json
    expect_err "control-point matrix size: expected 2 x 8 .*got 3 x 8"
    expect_err "three\.json"
    ;;

  problem_changed)
    need_swing
    # The same problem text plus a comment, next to the solution: the hash no longer matches.
    sed "s|urdf: ../../../models/|urdf: $models/|" "$data/planar_swing.yaml" >changed.yaml
    echo "# edited after planning" >>changed.yaml
    run 4 "$sipline" certify "$swing_solution" --problem changed.yaml --out "$work/c.json"
    expect_err "hash .* does not match .*changed\.yaml"
    # The solution naming the changed file itself.
    sed -E "s|^(    \"file\": ).*$|\1\"$work/changed.yaml\",|" "$swing_solution" >renamed.json
    run 4 "$sipline" certify renamed.json --out "$work/c.json"
    expect_err "renamed\.json: problem hash"
    # ... or a file that no longer exists.
    sed -E "s|^(    \"file\": ).*$|\1\"$work/gone.yaml\",|" "$swing_solution" >gone.json
    run 4 "$sipline" certify gone.json --out "$work/c.json"
    expect_err "gone\.yaml' does not exist"
    ;;

  infeasible)
    run 3 "$sipline" plan "$data/planar_infeasible.yaml" --out out --progress quiet
    expect_out "^status: (infeasible|iteration_limit)"
    expect_out "worst: torque\[joint1\]"
    [ -s out/solution.json ] || fail "no solution.json for the failed plan"
    grep -q '"status": "\(infeasible\|iteration_limit\)"' out/solution.json || fail "solution.json status"
    ;;

  contact_unreachable)
    # A contact target the robot cannot reach (the planar arm's tip, 1.1 m long, held at 2 m
    # from its base from T/2 on): the plan stops infeasible (exit 3: the penalty at its cap, the
    # violation not shrinking), naming the contact's held-position rows as the binding ones, and
    # writes its files.
    write_problem far.yaml "boundary: {start_posture: {joint1: 0.3, joint2: 0.3}}" \
      "contacts:" "  - {frame: tip, window: [0.5, 1], target: {position: [2.0, 0.0, 0.0]}, point: {mu: 0.5}}" \
      "objective: {type: none}" "evaluation: {order: 5}" \
      "solver: {max_outer_iterations: 14, max_inner_iterations: 20}"
    run 3 "$sipline" plan far.yaml --out out --threads 2 --progress quiet
    expect_out "^status: infeasible"
    expect_out "worst: contact_position\[tip\]\.x"
    [ -s out/solution.json ] || fail "no solution.json for the failed plan"
    # The contact rows of a solution are checked by name and order: permuted labels would give
    # each wrench row another's control points (issue 31).
    run "1|2" "$sipline" certify out/solution.json --out cert.json
    python3 - <<'PY2'
import json
s = json.load(open("out/solution.json"))
rows = s["contact_rows"]
assert rows[0] == "tip.Fx" and rows[1] == "tip.Fy", rows
rows[0], rows[1] = rows[1], rows[0]
json.dump(s, open("permuted.json", "w"), indent=2)
del s["contact_rows"]
json.dump(s, open("unlabelled.json", "w"), indent=2)
PY2
    run 4 "$sipline" certify permuted.json --out cert2.json
    expect_err "permuted\.json: 'contact_rows'\[0\] is 'tip\.Fy', the problem's row 0 is 'tip\.Fx'"
    [ -e cert2.json ] && fail "a solution with permuted contact rows was certified"
    run 4 "$sipline" certify unlabelled.json --out cert3.json
    expect_err "unlabelled\.json: missing field 'contact_rows'"
    run 4 "$sipline" plan far.yaml --out out2 --progress quiet --start permuted.json
    expect_err "--start permuted\.json: 'contact_rows'\[0\]"
    ;;

  evaluate_methods)
    for args in "--method taylor --order 5 --remainder none" "--method taylor --order 10" \
      "--method grid --grid-points 7" "--method interval --depth 2"; do
      # shellcheck disable=SC2086
      run 0 "$sipline" evaluate "$data/arm7_reach.yaml" $args --threads 2
      expect_out "^torque\[joint1\] "
      expect_out "^zmp_y_max "
      expect_out "^position\[flange\]\.x "
      expect_out "^method (taylor|grid|interval), order (5|10)"
    done
    ;;

  evaluate_coarse_grid)
    # 3 grid instants on 5 intervals: intervals without a sample must not show up as an
    # enclosure of the whole line (the grid knows nothing there), nor as a violation.
    run 0 "$sipline" evaluate "$data/arm7_reach.yaml" --method grid --grid-points 3
    if grep -Eq "(^| )-?inf( |$)" "$work/out.txt"; then fail "a row printed with an infinite bound"; fi
    if grep -Eq "^torque.* -[0-9.e+]+$" "$work/out.txt"; then fail "a negative worst margin at rest"; fi
    ;;

  plan_grid)
    # The classical method plans the swing at 10 instants; the rigorous certificate decides the
    # exit code (0 certified, 1 violated between the instants, 2 undecided), never a crash.
    run "0|1|2" "$sipline" plan "$data/planar_swing.yaml" --method grid --grid-points 10 --out out --progress quiet
    expect_out "^status: (converged_certified|converged_not_certified)"
    expect_out "^certificate: "
    ;;

  output_folder)
    # The output folder is replaced as a whole or not at all (files staged, then renamed), and
    # no file of an earlier run survives beside the new ones.
    cp -r "$root/plan_swing/out" out
    echo '<html>an earlier page</html>' >out/view.html
    before=$(md5sum out/solution.json out/trajectory.csv out/certificate.json)
    # models.json made unwritable (a directory in its place): exit 4, the folder unchanged.
    rm out/models.json && mkdir out/models.json
    run 4 "$sipline" plan "$data/planar_swing.yaml" --out out --progress quiet
    expect_err "models.json is a directory: nothing of the folder was changed"
    [ "$before" = "$(md5sum out/solution.json out/trajectory.csv out/certificate.json)" ] ||
      fail "a failed plan changed the folder"
    [ -f out/view.html ] || fail "a failed plan removed view.html"
    ls -a out | grep -q '\.tmp' && fail "temporary files left behind: $(ls -a out)"
    rmdir out/models.json
    # --no-certify: the earlier certificate (and page) are removed, not left beside the motion.
    run 0 "$sipline" plan "$data/planar_swing.yaml" --out out --progress quiet --no-certify
    [ -e out/certificate.json ] && fail "plan --no-certify left the earlier certificate.json"
    [ -e out/view.html ] && fail "plan left the earlier plan's view.html"
    for f in solution.json trajectory.csv models.json; do
      [ -s "out/$f" ] || fail "plan did not write out/$f"
    done
    grep -q '"problem_hash"' out/models.json || fail "models.json carries no problem hash"
    ;;

  certificate_binding)
    # A certificate is bound to the motion it proves; certify --check says whether it belongs.
    cp "$root/plan_swing/out/solution.json" "$root/plan_swing/out/certificate.json" .
    run 0 "$sipline" certify --check certificate.json solution.json
    expect_out "belongs to solution.json"
    grep -q '"motion_digest"' solution.json || fail "solution.json records no motion digest"
    grep -q '"elementary_functions": "mpfr"' certificate.json || fail "the default certificate is not on MPFR"
    run 0 "$sipline" certify solution.json --out fast.json --fast-libm
    grep -q '"elementary_functions": "libm+4ulp"' fast.json || fail "--fast-libm is not recorded"
    run 0 "$sipline" certify --check fast.json solution.json
    # An edited interior control point: the certificate no longer belongs (exit 1, naming it);
    # certifying the edit is a feature and gives a certificate of the edited motion.
    python3 - <<'PY'
import json
s = json.load(open("solution.json"))
s["control_points"][0][4] += 0.01  # an interior column: a free decision variable of its own
json.dump(s, open("edited.json", "w"))
PY
    run 1 "$sipline" certify --check certificate.json edited.json
    expect_out "differs: the motion"
    run "0|1|2" "$sipline" certify edited.json --out edited_cert.json
    run 0 "$sipline" certify --check edited_cert.json edited.json
    # A tied column edited alone (rest at start: columns 0..2 equal) is rejected, never repaired.
    python3 - <<'PY'
import json
s = json.load(open("solution.json"))
s["control_points"][0][1] += 1.5
json.dump(s, open("tied.json", "w"))
PY
    run 4 "$sipline" certify tied.json --out tied_cert.json
    expect_err "tied.json: .*joint joint1: (column 1 must equal the fixed start posture|columns 0 and 1 are tied)"
    expect_err "difference"
    ;;

  inspect)
    # The tree as sipline reads it, re-rootable; a bad URDF is exit 4 naming the file.
    run 0 "$sipline" inspect "$models/hrp2_like.urdf"
    expect_out "RLEG_JOINT0"
    expect_out "[Tt]otal mass"
    run 0 "$sipline" inspect "$models/hrp2_like.urdf" --root r_sole
    expect_out "RLEG_JOINT5"
    run 4 "$sipline" inspect "$models/hrp2_like.urdf" --root no_such_link
    expect_err "no_such_link"
    # A problem file: its model (frames added, the payload at its nominal mass), its uncertain
    # parameters and rows.
    sed -e "s#\.\./models/#$models/#" "$data/../../../examples/kick_payload.yaml" >payload.yaml
    run 0 "$sipline" inspect payload.yaml
    expect_out "RLEG_JOINT5"
    expect_out "uncertain payload\[r_hand\]\.mass in \[0.1, 1\], nominal 0.55"
    expect_out "14 control points per joint, 10 intervals"
    run 4 "$sipline" inspect payload.yaml --root r_sole
    expect_err "a problem file names its root"
    # Added frames with their rpy; uncertain friction ranges and the mu their rows take.
    sed -e "s#\.\./\.\./dynamics/#$data/../../dynamics/#" "$data/ankle_biped_step.yaml" >frames.yaml
    printf 'uncertain:\n  friction:\n    - {contact: r_sole, mu: [0.5, 0.8]}\n' >>frames.yaml
    run 0 "$sipline" inspect frames.yaml
    expect_out "l_sole: on l_ankle .*xyz \(0.03, 0, -0.08\), rpy \(-0.03, -0.05, 0\)"
    expect_out "uncertain friction\[r_sole\] mu in \[0.5, 0.8\]: its friction rows take mu = 0.5"
    # Empty files and JSON files: what inspect reads, not the XML parser's "document empty".
    for f in empty.yaml empty.urdf blank.json; do printf ' \n' >"$f"; done
    for f in empty.yaml empty.urdf blank.json; do
      run 4 "$sipline" inspect "$f"
      expect_err "$f: the file is empty: inspect reads a URDF robot description \(XML\) or a problem file"
    done
    printf '{"format": "sipline-solution/1"}\n' >solution.json
    run 4 "$sipline" inspect solution.json
    expect_err "solution\.json: a JSON file: inspect reads a URDF"
    ;;

  no_rows)
    # A valid problem without any continuous row (no torque limits, no contact, hold or box):
    # plan, certify, models and plot all work (models.json names no row).
    write_problem norows.yaml "boundary:" "  start_posture: {joint1: -1.2, joint2: 0.0}" \
      "  end_posture: {joint1: 0.3, joint2: 0.6}" "constraints:" "  torque_limits: {enabled: false}" \
      "objective: {type: none}"
    run 0 "$sipline" plan norows.yaml --out out --progress quiet
    expect_out "^status: converged_certified"
    grep -q '"row": null' out/models.json || fail "models.json of a row-less problem should name no row"
    run 0 "$sipline" certify out/solution.json
    run 0 "$sipline" models out/solution.json
    ;;

  option_sources)
    # A value out of range names where it came from: the problem file's key with its line and
    # column, or the flag; a value of the file is never blamed on a flag.
    write_problem threads.yaml "evaluation: {threads: 300}"
    run 4 "$sipline" evaluate threads.yaml
    expect_err "^sipline: error: threads.yaml:6:23: key 'evaluation.threads': expected an integer in \[0, 256\], got 300$"
    run 4 "$sipline" plan threads.yaml --out out
    expect_err "threads.yaml:6:23: key 'evaluation.threads'"
    ! grep -q -- "--threads" err.txt || fail "the file's evaluation.threads blamed on --threads"
    write_problem depth.yaml "certification: {max_depth: 25}"
    run 4 "$sipline" plan depth.yaml --out out
    expect_err "^sipline: error: depth.yaml:6:28: key 'certification.max_depth': expected an integer in \[0, 20\], got 25$"
    ! grep -q -- "--max-depth" err.txt || fail "the file's certification.max_depth blamed on --max-depth"
    write_problem order.yaml "evaluation: {order: 7}"
    run 4 "$sipline" evaluate order.yaml
    expect_err "^sipline: error: order.yaml:6:21: key 'evaluation.order': Taylor order 7 is not built"
    write_problem good.yaml
    run 4 "$sipline" evaluate good.yaml --order 7
    expect_err "^sipline: error: --order: Taylor order 7 is not built"
    run 4 "$sipline" plan good.yaml --out out --threads 300
    expect_err "^sipline: error: --threads: expected an integer in \[0, 256\], got 300$"
    run 4 "$sipline" certify "$swing_solution" --max-depth 25
    expect_err "^sipline: error: --max-depth: expected an integer in \[0, 20\], got 25$"
    run 4 "$sipline" plan good.yaml --out out --method interval
    expect_err "^sipline: error: --method: plan supports taylor or grid, got interval$"
    ;;

  option_ranges)
    # One range per option, the YAML reader's (docs/problem-format.md): clear errors, no hang,
    # no huge allocation.
    write_problem good.yaml
    run 4 "$sipline" evaluate good.yaml --method interval --depth 60
    expect_err "--depth: expected an integer in \[0, 16\], got 60"
    run 4 "$sipline" evaluate good.yaml --method grid --grid-points 2000000000
    expect_err "--grid-points: expected an integer in \[2, 20000\]"
    run 4 "$sipline" plan good.yaml --out out --samples 100000000
    expect_err "--samples: expected an integer in \[2, 20001\]"
    run 4 "$sipline" plan good.yaml --out out --threads 100000
    expect_err "--threads: expected an integer in \[0, 256\]"
    run 4 "$sipline" evaluate good.yaml --threads -5
    expect_err "--threads: expected an integer in \[0, 256\], got -5"
    run 4 "$sipline" certify "$swing_solution" --max-depth 99
    expect_err "--max-depth: expected an integer in \[0, 20\]"
    run 4 "$sipline" plan good.yaml --out out --remainder none
    expect_err "--tighten-by-remainder"
    run 4 "$sipline" evaluate good.yaml --solution "$swing_solution"
    expect_err "a solution of another problem"
    run 4 "$sipline" plan good.yaml --out out --tighten-by-remainder maybe
    expect_err "--tighten-by-remainder: expected on or off"
    run 4 "$sipline" plan good.yaml --out out --jacobian numeric
    expect_err "--jacobian: expected auto, analytic or jet, got 'numeric'"
    [ -e out ] && fail "a rejected plan created its output folder"
    ;;

  check_rederives)
    # certify --check trusts nothing the certificate says (issue 31): it re-certifies the
    # solution with the certificate's recorded settings and fails on any entry that disagrees,
    # on a certificate that does not prove every constraint, and on pre-SHA-256 digests.
    need_swing
    cp "$root/plan_swing/out/solution.json" "$root/plan_swing/out/certificate.json" .
    run 0 "$sipline" certify --check certificate.json solution.json
    expect_out "^certified: the problem's model \(no uncertain parameters\)"
    expect_out "^verified: every constraint proven"
    # A violated motion, certified honestly: --check re-derives it and says NOT all proven.
    tamper_cp solution.json swung.json 1 4 2.5
    run 1 "$sipline" certify swung.json --out swung_cert.json
    run 1 "$sipline" certify --check swung_cert.json swung.json
    expect_out "^not verified: NOT all proven \([1-9][0-9]* violated"
    # The same certificate forged: every entry "proven", the summary all proven.
    python3 - <<'PY2'
import json
c = json.load(open("swung_cert.json"))
for e in c["entries"]:
    e["status"] = "proven"
    e.pop("witness", None)
n = len(c["entries"])
c["summary"].update(proven=n, violated=0, undecided=0, all_proven=True)
json.dump(c, open("forged.json", "w"), indent=1)
# A proven certificate with one enclosure narrowed: the verdicts are right, the numbers are not.
c = json.load(open("certificate.json"))
e = next(e for e in c["entries"] if e["kind"] == "torque")
e["enclosure"][1] = e["enclosure"][1] - 0.5
json.dump(c, open("narrowed.json", "w"), indent=1)
# A certificate of the solution's motion under another order: the recorded settings are used.
PY2
    run 1 "$sipline" certify --check forged.json swung.json
    expect_out "^not verified: the certificate disagrees with the re-derived one"
    expect_out "entries\[[0-9]+\] \(torque\[joint2\], interval [0-9]+\): status proven, re-derived violated"
    expect_out "summary .* all proven; re-derived"
    run 1 "$sipline" certify --check narrowed.json solution.json
    expect_out "entries\[[0-9]+\] \(torque\[joint[12]\], interval [0-9]+\): enclosure \["
    # A certificate made with other settings is re-derived with them (order 5, depth 8).
    run 0 "$sipline" certify solution.json --out order5.json --order 5 --max-depth 8
    run 0 "$sipline" certify --check order5.json solution.json
    expect_out "re-derived: .*order 5"
    # --check takes its settings from the certificate: flags that would change them are refused.
    run 4 "$sipline" certify --check certificate.json solution.json --order 5
    expect_err "--check re-certifies with the certificate's recorded settings"
    # Digests of an older sipline (16 hex digits, 64-bit FNV-1a) bind nothing: refused, with
    # what to do.
    sed -E 's/"motion_digest": "[0-9a-f]+"/"motion_digest": "5e0c41d7a9b2c3f1"/' certificate.json >old_cert.json
    run 4 "$sipline" certify --check old_cert.json solution.json
    expect_err "old_cert\.json: field 'motion_digest' '5e0c41d7a9b2c3f1' is a 64-bit FNV-1a digest .*certify the solution again"
    sed -E 's/^(    "hash": )"[0-9a-f]+"/\1"f98c24962819f2a2"/' solution.json >old_solution.json
    run 4 "$sipline" certify old_solution.json
    expect_err "old_solution\.json: field 'problem\.hash' 'f98c24962819f2a2' is a 64-bit FNV-1a digest .*plan the problem again"
    grep -Eq '"motion_digest": "[0-9a-f]{64}"' certificate.json || fail "the motion digest is not SHA-256 (64 hex digits)"
    grep -Eq '"hash": "[0-9a-f]{64}"' solution.json || fail "the problem hash is not SHA-256 (64 hex digits)"
    grep -q '"scope": "box"' certificate.json || fail "certificate.json does not say it is the box's"
    ;;

  point_certificate)
    # certify --at P: a point certificate, in its own file (certificate_at.json by default),
    # saying so in the text, the JSON and --check; never passing for the box's certificate.
    sed -e "s|urdf: ../../../models/|urdf: $models/|" -e 's/joint2: 3.78}/joint2: 10.0}/' \
      "$data/planar_swing.yaml" >payload.yaml
    printf 'uncertain:\n  payload:\n    - {frame: tip, mass: [0.0, 0.1]}\n' >>payload.yaml
    run 0 "$sipline" plan payload.yaml --out out --progress quiet
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    box=$(md5sum out/certificate.json)
    run 0 "$sipline" certify out/solution.json --at "payload[tip].mass=0.05"
    expect_out "^certificate: point certificate at payload\[tip\]\.mass=0\.05: "
    expect_out "^certified: point certificate at payload\[tip\]\.mass=0\.05 \(that model only, not the uncertain box\)"
    expect_out "wrote out/certificate_at\.json"
    [ "$box" = "$(md5sum out/certificate.json)" ] || fail "certify --at replaced the box's certificate.json"
    grep -q '"scope": "point"' out/certificate_at.json || fail "certificate_at.json does not say it is a point certificate"
    grep -q '"point_certificate_at": "payload\[tip\].mass=0.05"' out/certificate_at.json ||
      fail "certificate_at.json does not name its point"
    # As the box's certificate: not verified, and told why.
    run 1 "$sipline" certify --check out/certificate_at.json out/solution.json
    expect_out "^certified: point certificate at payload\[tip\]\.mass=0\.05"
    expect_out "^not verified: point certificate at payload\[tip\]\.mass=0\.05 proves that model only, not the uncertain box"
    # As a point certificate at its own point: verified; at another point: not.
    run 0 "$sipline" certify --check out/certificate_at.json out/solution.json --at "payload[tip].mass=0.05"
    expect_out "^verified: point certificate at payload\[tip\]\.mass=0\.05"
    run 1 "$sipline" certify --check out/certificate_at.json out/solution.json --at "payload[tip].mass=0.06"
    expect_out "not at payload\[tip\]\.mass=0\.06"
    run 0 "$sipline" certify --check out/certificate.json out/solution.json
    expect_out "^certified: the whole uncertain box \(payload\[tip\]\.mass in \[0, 0\.1\]\)"
    # The point certificate relabelled as the box's: the re-derivation over the box disagrees.
    python3 - <<'PY2'
import json
c = json.load(open("out/certificate_at.json"))
c["scope"] = "box"
del c["point_certificate_at"]
json.dump(c, open("relabelled.json", "w"), indent=1)
PY2
    run 1 "$sipline" certify --check relabelled.json out/solution.json
    expect_out "disagrees with the re-derived one"
    # One parameter named twice.
    run 4 "$sipline" certify out/solution.json --out twice.json --at "payload[tip].mass=0.05, payload[tip].mass=0.02"
    expect_err "--at: parameter 'payload\[tip\]\.mass' is named twice"
    [ -e twice.json ] && fail "a rejected --at wrote a certificate"
    ;;

  nonfinite_rows)
    # Rows that cannot be evaluated or whose enclosure is not finite (a control point of 1e200:
    # the torques square velocities of ~1e200, inf - inf = NaN) are undecided at once with the
    # reason, not bisected 2^20 times at --max-depth 20. (This case used to plan a capsule
    # obstacle from x = -1e200 to 1e200; such geometry is now refused at load:
    # geometry_overflow.)
    need_swing
    cp -r "$root/plan_swing/out" big
    python3 - <<'PY2'
import json
s = json.load(open("big/solution.json"))
s["control_points"][1][4] = 1e200
json.dump(s, open("big/solution.json", "w"), indent=1)
PY2
    run 1 "$sipline" certify big/solution.json --out cert.json --max-depth 20 --threads 2
    expect_out "undecided torque\[joint[12]\] .*\((cannot evaluate: |the enclosure is not finite)"
    python3 - <<'PY2' || fail "a non-finite row was bisected or left without a reason"
import json
c = json.load(open("cert.json"))
torque = [e for e in c["entries"] if e["kind"] == "torque"]
assert torque, "no torque entry"
for e in torque:
    assert e["status"] == "undecided" and e["depth"] == 0 and e.get("note"), e
PY2
    # evaluate names the intervals it cannot evaluate (taylor) or the rows whose samples are not
    # finite (grid): it used to end with an unplaced "Interval: NaN bound", and the grid dropped
    # the NaN samples and printed positive margins. The interval method's enclosures are the
    # whole line there, rigorously, without a NaN.
    for method in taylor interval grid; do
      run 0 "$sipline" evaluate "$data/planar_swing.yaml" --solution big/solution.json --method "$method"
      case $method in
        taylor) expect_out "^not evaluable: interval 0 \[0, 0\.75\] s: cannot evaluate \(sipline::" ;;
        grid) expect_out "^not evaluable: row torque\[joint1\]: (nan|-?inf) at t = [0-9.e+-]+ s \(interval 0\): unbounded on that interval" ;;
      esac
      expect_out "^torque\[joint1\] +-inf +inf +-inf$"
    done
    # models (the figure of one row's Taylor models): placed at the row and the interval.
    run 4 "$sipline" models big/solution.json --out models.json
    expect_err "row torque\[joint[12]\], interval [0-9]+ \[[0-9.e+-]+, [0-9.e+-]+\] s: cannot evaluate its Taylor model"
    ;;

  plot_no_shell)
    # plot starts python3 without a shell: a folder name with quotes and $(...) runs nothing.
    need_swing
    dir="pl'\$(touch INJECTED)'x"
    cp -r "$root/plan_swing/out" "$dir"
    run "0|1" "$sipline" plot "$dir" --out figs
    [ -e INJECTED ] && fail "sipline plot ran a command from the folder's name"
    [ -e "$dir/INJECTED" ] && fail "sipline plot ran a command from the folder's name"
    # DIR/plots a file: a message, not a Python traceback.
    cp -r "$root/plan_swing/out" plotfile
    echo "not a folder" >plotfile/plots
    run 1 "$sipline" plot plotfile
    if ! grep -q "matplotlib is not available" err.txt; then
      expect_err "plotfile/plots exists and is not a directory"
      grep -q "Traceback" err.txt && fail "plot printed a Python traceback"
    fi
    ;;

  view_checks)
    # view refuses what it cannot show truthfully: a stale certificate (the motion edited after
    # certifying), malformed entries (placed, no crash), --samples beyond the shared range.
    need_swing
    printf '<html><script>const data = @SIPLINE_VIEW_DATA@;</script></html>\n' >bundle.html
    cp -r "$root/plan_swing/out" v
    run 0 "$sipline" view v --bundle bundle.html
    grep -q '"format":"sipline-view/1"' v/view.html || fail "the page has no data"
    run 4 "$sipline" view v --bundle bundle.html --samples 100000000
    expect_err "--samples: expected an integer in \[2, 20001\]"
    cp -r v stale
    python3 - <<'PY2'
import json
s = json.load(open("stale/solution.json"))
s["control_points"][0][4] += 0.01
json.dump(s, open("stale/solution.json", "w"), indent=2)
PY2
    rm -f stale/view.html
    run 4 "$sipline" view stale --bundle bundle.html
    expect_err "stale/certificate\.json: the certificate is stale: it proves the motion [0-9a-f]{64}, not the motion of stale/solution\.json"
    [ -e stale/view.html ] && fail "view wrote a page for a stale certificate"
    # Malformed entries: each refused naming the file and the entry, never a crash.
    for edit in 'bounds=[]' 't=[]' 'enclosure=[]' 'status=5' 'kind=5' 'interval="x"' 'depth="x"' \
      'witness={"t": "x"}' 'margin=[1]'; do
      rm -rf bad && cp -r v bad
      python3 - "$edit" <<'PY2'
import json, sys
key, value = sys.argv[1].split("=", 1)
c = json.load(open("bad/certificate.json"))
c["entries"][3][key] = json.loads(value)
json.dump(c, open("bad/certificate.json", "w"), indent=1)
PY2
      run 4 "$sipline" view bad --bundle bundle.html
      expect_err "bad/certificate\.json: entries\[3\]"
    done
    # Fields of the wrong type: the file, the entry and the field named, what it holds, never
    # the JSON library's own type_error text.
    for edit in 'entries.3.constraint=5' 'entries.3.unit=[1]' 'entries.3.kind={}' \
      'entries.3.witness={"value": 1}' 'entries.3.one_sided="upper"' 'entries.3.note=5' \
      'summary.proven="x"' 'scope=5' 'order=1.5' 'uncertain=[]'; do
      rm -rf bad && cp -r v bad
      python3 - "$edit" <<'PY2'
import json, sys
path, value = sys.argv[1].split("=", 1)
c = json.load(open("bad/certificate.json"))
node, keys = c, path.split(".")
for k in keys[:-1]:
    node = node[int(k)] if k.isdigit() else node[k]
node[keys[-1]] = json.loads(value)
json.dump(c, open("bad/certificate.json", "w"), indent=1)
PY2
      run 4 "$sipline" view bad --bundle bundle.html
      expect_err "bad/certificate\.json: "
      expect_err "field '|missing field|expected"
      grep -q "json.exception" err.txt && fail "view $edit: the JSON library's message, not a placed one"
    done
    ;;

  view_meshes)
    # view embeds mesh files only from the URDF's folder and --package-root folders; a mesh
    # outside them is refused naming the link and the path.
    mkdir -p robot/meshes pkgs/planar_pkg
    printf 'solid link1\nendsolid link1\n' >robot/meshes/link1.stl
    printf 'solid pkg\nendsolid pkg\n' >pkgs/planar_pkg/link2.stl
    printf '<html><script>const data = @SIPLINE_VIEW_DATA@;</script></html>\n' >bundle.html
    mesh_urdf() {  # mesh_urdf OUT LINK1_MESH LINK2_MESH
      sed -e "s#<link name=\"link1\">#<link name=\"link1\"><visual><geometry><mesh filename=\"$2\"/></geometry></visual>#" \
        -e "s#<link name=\"link2\">#<link name=\"link2\"><visual><geometry><mesh filename=\"$3\"/></geometry></visual>#" \
        "$models/planar_2link.urdf" >"robot/$1"
    }
    mesh_plan() {  # mesh_plan URDF OUT
      sed -e "s|urdf: ../../../models/planar_2link.urdf|urdf: $work/robot/$1|" "$data/planar_swing.yaml" >"robot/$2.yaml"
      run 0 "$sipline" plan "robot/$2.yaml" --out "$2" --progress quiet
    }
    mesh_urdf good.urdf meshes/link1.stl package://planar_pkg/link2.stl
    mesh_plan good.urdf good
    run 0 "$sipline" view good --bundle bundle.html --package-root pkgs
    grep -q '"package://planar_pkg/link2.stl":"' good/view.html || fail "the mesh under --package-root was not embedded"
    grep -q '"meshes/link1.stl":"' good/view.html || fail "the mesh beside the URDF was not embedded"
    mesh_urdf etc.urdf file:///etc/hostname meshes/link1.stl
    mesh_plan etc.urdf etc
    run 4 "$sipline" view etc --bundle bundle.html
    expect_err "etc\.urdf: link 'link1': mesh 'file:///etc/hostname' resolves to /etc/hostname, outside the URDF's folder"
    [ -e etc/view.html ] && fail "view wrote a page embedding /etc/hostname"
    mesh_urdf up.urdf meshes/link1.stl 'package://x/../../../../../../../../etc/hostname'
    mesh_plan up.urdf up
    run 4 "$sipline" view up --bundle bundle.html --package-root pkgs
    expect_err "up\.urdf: link 'link2': mesh 'package://x/\.\./.*etc/hostname' resolves to .*etc/hostname, outside the URDF's folder .* and every --package-root"
    ;;

  interrupted_plan)
    # A plan interrupted by SIGINT or SIGTERM during its solve leaves no new --out folder behind
    # (the folder it made, still empty, is removed); the temporary files of a plan that was killed
    # (".NAME.tmpPID" of a process that is gone) are removed by the next plan into that folder,
    # those of a running process are not.
    sed -e "s#\.\./models/#$models/#" "$data/../../../examples/kick.yaml" >kick.yaml
    for sig in INT TERM; do
      # SIGINT of a background job is ignored by default: restore it before exec.
      python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execv(sys.argv[1], sys.argv[1:])' \
        "$sipline" plan kick.yaml --out "fresh_$sig" --threads 1 --progress quiet >out.txt 2>err.txt &
      pid=$!
      for _ in $(seq 1 1200); do [ -d "fresh_$sig" ] && break; sleep 0.05; done
      [ -d "fresh_$sig" ] || fail "plan never created fresh_$sig"
      sleep 0.3
      kill -s "$sig" "$pid"
      wait "$pid"
      echo "plan after SIG$sig: exit $?"
      [ -e "fresh_$sig" ] && fail "a plan interrupted by SIG$sig left its new --out folder fresh_$sig"
    done
    need_swing
    cp -r "$root/plan_swing/out" out
    sleep 0 &
    dead=$!
    wait "$dead"
    echo partial >"out/.solution.json.tmp$dead"
    echo partial >"out/.trajectory.csv.tmp$dead"
    echo running >"out/.solution.json.tmp$$"
    run 0 "$sipline" plan "$data/planar_swing.yaml" --out out --progress quiet
    [ -e "out/.solution.json.tmp$dead" ] && fail "a killed plan's temporary solution file survived the next plan"
    [ -e "out/.trajectory.csv.tmp$dead" ] && fail "a killed plan's temporary trajectory survived the next plan"
    [ -e "out/.solution.json.tmp$$" ] || fail "the next plan removed a running process's temporary file"
    ;;

  certify_motion)
    # certify PROBLEM --motion FILE: the planned swing's trajectory.csv, every 20th sample kept,
    # is a motion file; quintic pieces through q, q', q'' certify, the folder re-checks
    # (certify --check), re-certifies and views like a plan's; cubic Hermite pieces report where
    # q'' jumps. A fast hand-made swing violates its torque limits with witnesses (exit 1).
    need_swing
    awk 'NR == 1 || (NR - 2) % 20 == 0' "$root/plan_swing/out/trajectory.csv" >sub.csv
    run 0 "$sipline" certify "$data/planar_swing.yaml" --motion sub.csv --interpolation quintic --out m --threads 2
    expect_out "^motion: sub.csv, quintic, 20 pieces of degree 5, C\^2"
    expect_out "certificate: [0-9]+ proven, 0 violated, 0 undecided"
    expect_out "differs from it by at most [0-9.e+-]+ in q"
    for f in solution.json certificate.json trajectory.csv models.json; do
      [ -s "m/$f" ] || fail "certify --motion did not write m/$f"
    done
    grep -q '"interpolation": "quintic"' m/certificate.json || fail "certificate.json has no motion block"
    grep -q '"sha256": "[0-9a-f]\{64\}"' m/solution.json || fail "solution.json has no motion sha256"
    grep -q '"status": "motion"' m/solution.json || fail "solution.json status is not motion"
    run 0 "$sipline" certify --check m/certificate.json m/solution.json
    expect_out "^verified: every constraint proven"
    run 0 "$sipline" certify m/solution.json --out m/again.json
    # A stub page (the sanitizer build bundles no viewer): the page's data is what is checked.
    printf '<html><script>const data = @SIPLINE_VIEW_DATA@;</script></html>\n' >bundle.html
    run 0 "$sipline" view m --bundle bundle.html
    [ -s m/view.html ] || fail "view did not write m/view.html"
    grep -q '"format":"sipline-view/1"' m/view.html || fail "the motion's page has no data"
    run 0 "$sipline" certify "$data/planar_swing.yaml" --motion sub.csv --interpolation cubic-hermite --out h --threads 2
    expect_out "q'' jumps at 19 breakpoints \(C\^1 motion"
    grep -q '"acceleration_jumps"' h/certificate.json || fail "a C^1 motion's certificate names no acceleration jumps"
    printf 't,q:joint1,q:joint2,qd:joint1,qd:joint2\n0,-1.2,0,0,0\n0.3,0.3,0.6,0,0\n0.6,-1.2,0,0,0\n' >fast.csv
    run 1 "$sipline" certify "$data/planar_swing.yaml" --motion fast.csv --interpolation cubic-hermite --out f
    expect_out "violated torque\[joint1\] on .* witness t = "
    grep -q '"witness"' f/certificate.json || fail "the violating motion's certificate has no witness"
    ;;

  plan_from_motion)
    # plan --from-motion FILE: the swing planned from a motion file (its subsampled
    # trajectory.csv, and a fast swing that violates its torque limits): the problem's B-spline
    # fitted to it starts the plan, which certifies and reports its deviation from the motion.
    need_swing
    awk 'NR == 1 || (NR - 2) % 20 == 0' "$root/plan_swing/out/trajectory.csv" >sub.csv
    run 0 "$sipline" plan "$data/planar_swing.yaml" --out out --progress quiet --from-motion sub.csv --interpolation quintic
    expect_out "^from motion sub.csv: the problem's B-spline fitted to it \(least squares\), largest deviation"
    expect_out "^status: converged_certified"
    expect_out "^deviation from the motion: largest \|q - q_motion\| = "
    printf 't,q:joint1,q:joint2,qd:joint1,qd:joint2\n0,-1.2,0,0,0\n0.3,0.3,0.6,0,0\n0.6,-1.2,0,0,0\n' >fast.csv
    run 0 "$sipline" plan "$data/planar_swing.yaml" --out out2 --progress quiet --from-motion fast.csv --interpolation cubic-hermite
    expect_out "^status: converged_certified"
    expect_out "^deviation from the motion: largest"
    # objective.track: the certified motion nearest a fast swing that ends at the end posture (no
    # torque term), its deviation printed and in solution.json, and smaller than that of the plan
    # merely started there (1.40 and 0.52 rad when written).
    printf 't,q:joint1,q:joint2,qd:joint1,qd:joint2\n0,-1.2,0,0,0\n0.35,0.6,1.0,0,0\n0.7,0.3,0.6,0,0\n' >fast2.csv
    run 0 "$sipline" plan "$data/planar_swing.yaml" --out out2 --progress quiet --from-motion fast2.csv --interpolation cubic-hermite
    free=$(sed -nE 's/^deviation from the motion: largest \|q - q_motion\| = ([^ ]+) .*/\1/p' "$work/out.txt")
    sed -e "s#^  urdf: .*#  urdf: $data/../../../models/planar_2link.urdf#" \
        -e 's/^  type: torque_change_squared$/  type: none\n  track: {motion: fast2.csv, weight: 100, interpolation: cubic-hermite}/' \
        "$data/planar_swing.yaml" >track.yaml
    run 0 "$sipline" plan track.yaml --out out4 --progress quiet --from-motion fast2.csv --interpolation cubic-hermite
    expect_out "^status: converged_certified"
    expect_out "^track: deviation from .*fast2.csv: largest \|q - q_motion\| = "
    tracked=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["track"]["deviation"]["max"])' out4/solution.json)
    echo "deviation from fast2.csv: $free started there, $tracked tracked"
    python3 -c 'import sys; a, b = map(float, sys.argv[1:]); sys.exit(0 if a < 0.5 * b else 1)' "$tracked" "$free" ||
      fail "the tracked plan's deviation $tracked is not below half the untracked one's $free"
    sed -e 's/weight: 100/weight: 0/' track.yaml >bad_track.yaml
    run 4 "$sipline" plan bad_track.yaml --out out5
    expect_err "bad_track.yaml:[0-9]+:[0-9]+: key 'objective.track.weight': value 0 is not in \(0, 1e12\]"
    sed -e 's/motion: fast2.csv/motion: gone.csv/' track.yaml >bad_track.yaml
    run 4 "$sipline" plan bad_track.yaml --out out5
    expect_err "bad_track.yaml:[0-9]+:[0-9]+: key 'objective.track.motion': .*gone.csv: cannot open the motion file"
    # --step: knots without times (a fixed-step integrator's states), H apart.
    printf 'q:joint1,q:joint2,qd:joint1,qd:joint2\n-1.2,0,0,0\n-1,0.2,0.5,0.5\n-0.9,0.3,0,0\n' >steps.csv
    run "0|1|2" "$sipline" certify "$data/planar_swing.yaml" --motion steps.csv --interpolation euler-semi-implicit --step 0.5 --out out6
    expect_out "^motion: steps.csv, euler-semi-implicit, 2 pieces of degree 2, C\^1 at the breakpoints, T = 1 s"
    run 4 "$sipline" certify "$data/planar_swing.yaml" --motion steps.csv --interpolation euler-semi-implicit --step -1 --out out6
    expect_err "--step -1: the knots' step must be a positive finite number of seconds"
    run 4 "$sipline" certify "$data/planar_swing.yaml" --motion steps.csv --interpolation euler-semi-implicit --out out6
    expect_err "steps.csv:1: no column 't' \(the knot times, s; or give the fixed step: --step H\)"
    printf 't,q:joint1,q:joint2,qd:joint1,qd:joint2\n0,-1.2,0,0,0\n0.5,-1,0.2,0.5,0.5\n1.1,-0.9,0.3,0,0\n' >steps.csv
    run 4 "$sipline" certify "$data/planar_swing.yaml" --motion steps.csv --interpolation euler-semi-implicit --step 0.5 --out out6
    expect_err "steps.csv:4: column 't': 1.1 s, but knot 2 of step 0.5 s \(--step\) is at 1 s"
    run 4 "$sipline" plan "$data/planar_swing.yaml" --out out3 --from-motion fast.csv
    expect_err "fast.csv: a knot file needs --interpolation KIND"
    run 4 "$sipline" plan "$data/planar_swing.yaml" --out out3 --from-motion fast.csv --interpolation quintic --start "$swing_solution"
    expect_err "--start and --from-motion: give one starting point"
    ;;

  certify_motion_bad_input)
    # Each bad motion is exit 4 with a message naming the file and line (or key) and the column.
    p="$data/planar_swing.yaml"
    head='t,q:joint1,q:joint2,qd:joint1,qd:joint2'
    printf '%s\n0,-1.2,0,0,0\n1,-1,0.2,0,0\n1,-1,0.2,0,0\n' "$head" >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation cubic-hermite
    expect_err "m.csv:4: column 't': 1 s does not increase"
    printf '%s\n0,-1.2,0,0,0\n1,nan,0.2,0,0\n' "$head" >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation cubic-hermite
    expect_err "m.csv:3: column 2 'q:joint1': 'nan' is not a finite number"
    printf 't,q:joint1\n0,-1.2\n1,-1\n' >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation natural-cubic
    expect_err "m.csv: joint 'joint2' of the robot is missing"
    printf 't,q:joint1,q:joint2,q:elbow\n0,-1.2,0,0\n1,-1,0,0\n' >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation natural-cubic
    expect_err "m.csv: joint 'elbow' is not a joint of the robot"
    printf '%s\n0,-1.2,0,0,0\n' "$head" >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation quintic
    expect_err "m.csv: 1 knot\(s\): interpolation quintic needs at least 2 knots"
    printf '%s\n0,-1.2,0,0,0\n5,-1,0.2,0,0\n' "$head" >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation cubic-hermite
    expect_err "m.csv:3: the motion lasts 5 s, outside the problem's duration \[0.6, 3\] s"
    printf '%s\n0,-1,0,0,0\n1,-1,0.2,0,0\n' "$head" >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation cubic-hermite
    expect_err "m.csv:2: joint 'joint1' starts at -1, the problem's start posture has -1.2"
    printf 't,q:joint1,q:joint2\n0,-1.2,0\n1,-1,0\n' >m.csv
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation cubic-hermite
    expect_err "m.csv: interpolation cubic-hermite needs velocities \(qd\) at every knot"
    run 4 "$sipline" certify "$p" --motion m.csv --interpolation linear
    expect_err "--interpolation: unknown interpolation 'linear'"
    run 4 "$sipline" certify "$p" --motion m.csv
    expect_err "m.csv: a knot file needs --interpolation KIND"
    printf '{"format": "sipline-ppoly/1", "breakpoints": [0, 1], "coefficient_order": "up", "joints": {}}' >m.json
    run 4 "$sipline" certify "$p" --motion m.json
    expect_err "m.json: key 'coefficient_order': expected \"descending\""
    ;;

  geometry_overflow)
    # Geometry whose squares and products overflow is refused at load, placed: the rod from
    # -1e154 to 1e154 through the start posture was certified (|b - a|^2 = inf), the same rod at
    # +-10 m is refused as a collision; a plane normal of 1e300 normalised to 0; a payload offset
    # of 1e300 met the model's own finiteness check, unplaced.
    rod() {
      write_problem "$1" "boundary: {start_posture: {joint1: 0.0}}" "collisions:" "  geometry:" \
        "    - {link: link2, spheres: [{centre: [0.25, 0, 0], radius: 0.05}]}" "  obstacles:" \
        "    - {name: rod, type: capsule, a: [-$2, 0, 0], b: [$2, 0, 0], radius: 0.1}" \
        "  pairs: [{a: link2, b: rod}]"
    }
    rod rod10.yaml 10
    run 4 "$sipline" plan rod10.yaml --out out --progress quiet
    expect_err "rod10\.yaml:[0-9]+:[0-9]+: key 'collisions\.pairs\[0\]': the start posture is already in collision: .*gap -0\.15[0-9]* m, below the clearance 0 m"
    for x in 1e154 1e200; do
      rod "rod$x.yaml" "$x"
      run 4 "$sipline" plan "rod$x.yaml" --out out --progress quiet
      expect_err "rod$x\.yaml:11:[0-9]+: key 'collisions\.obstacles\[0\]\.a': -${x/e/e\\+} is too large: every point, length, radius and angle of the geometry is at most 1e\+06 in magnitude"
    done
    write_problem plane.yaml "collisions:" "  geometry:" \
      "    - {link: link2, spheres: [{centre: [0.25, 0, 0], radius: 0.05}]}" "  obstacles:" \
      "    - {name: floor, type: plane, point: [0, 0, -1], normal: [0, 0, 1e300]}" \
      "  pairs: [{a: link2, b: floor}]"
    run 4 "$sipline" plan plane.yaml --out out --progress quiet
    expect_err "key 'collisions\.obstacles\[0\]\.normal': 1e\+300 is too large"
    write_problem ball.yaml "collisions:" "  geometry:" \
      "    - {link: link2, spheres: [{centre: [0.25, 0, 0], radius: 1e200}]}" "  obstacles:" \
      "    - {name: ball, type: sphere, centre: [0, 0, 3], radius: 0.1}" \
      "  pairs: [{a: link2, b: ball}]"
    run 4 "$sipline" plan ball.yaml --out out --progress quiet
    expect_err "key 'collisions\.geometry\[0\]\.spheres\[0\]\.radius': 1e\+200 is too large"
    write_problem capsule.yaml "collisions:" "  geometry:" \
      "    - {link: link2, capsules: [{a: [-1e200, 0, 0], b: [1e200, 0, 0], radius: 0.05}]}"
    run 4 "$sipline" plan capsule.yaml --out out --progress quiet
    expect_err "key 'collisions\.geometry\[0\]\.capsules\[0\]\.a': -1e\+200 is too large"
    write_problem frame.yaml "constraints:" "  frame_box: [{frame: far, min: [-1, -1, -1], max: [1, 1, 1]}]"
    sed -i 's/^  root: base$/  root: base\n  frames: [{name: far, parent: link2, xyz: [1e300, 0, 0]}]/' frame.yaml
    run 4 "$sipline" plan frame.yaml --out out --progress quiet
    expect_err "key 'robot\.frames\[0\]\.xyz': 1e\+300 is too large"
    write_problem payload.yaml "uncertain:" "  payload: [{frame: tip, mass: [0.1, 1], offset: [1e300, 0, 0]}]"
    run 4 "$sipline" plan payload.yaml --out out --progress quiet
    expect_err "payload\.yaml:[0-9]+:[0-9]+: key 'uncertain\.payload\[0\]\.offset': 1e\+300 is too large"
    grep -q "setBodyInertia" err.txt && fail "the payload offset reached the model's own check"
    write_problem box.yaml "uncertain:" "  payload: [{frame: tip, mass: [0.1, 1], offset: [[0, 1e300], [0, 0], [0, 0]]}]"
    run 4 "$sipline" plan box.yaml --out out --progress quiet
    expect_err "key 'uncertain\.payload\[0\]\.offset\[0\]': 1e\+300 is too large"
    # A URDF <collision> cylinder too long to cover: placed at robot.urdf, naming the link.
    sed 's#<link name="link2">#<link name="link2"><collision><geometry><cylinder radius="0.05" length="1e200"/></geometry></collision>#' \
      "$models/planar_2link.urdf" >long.urdf
    write_problem long.yaml "collisions:" "  obstacles: [{name: ball, type: sphere, centre: [0, 0, 3], radius: 0.1}]" \
      "  pairs: [{a: link2, b: ball}]"
    sed -i "s#urdf: .*#urdf: $work/long.urdf#" long.yaml
    run 4 "$sipline" plan long.yaml --out out --progress quiet
    expect_err "long\.yaml:2:[0-9]+: key 'robot\.urdf': link 'link2': its <collision> geometry: "
    ;;

  resource_limits)
    # Files beyond the documented sizes are refused before they are parsed; a device never read.
    write_problem big.yaml "# padding"
    head -c 5000000 /dev/zero | tr '\0' '#' >>big.yaml
    run 4 "$sipline" plan big.yaml --out out --progress quiet
    expect_err "big\.yaml: the problem file has [0-9]+ bytes, more than the 4194304 \(4 MiB\) a problem file may have"
    write_problem dev.yaml
    sed -i "s#urdf: .*#urdf: /dev/zero#" dev.yaml
    run 4 timeout 60 "$sipline" plan dev.yaml --out out --progress quiet
    expect_err "key 'robot\.urdf': .*/dev/zero: not a regular file, not a URDF file"
    write_problem ok.yaml
    run 0 "$sipline" plan ok.yaml --out ok --progress quiet
    python3 - <<'PY2'
import json
s = json.load(open("ok/solution.json"))
s["problem"]["file"] = "/dev/zero"
json.dump(s, open("ok/solution.json", "w"), indent=1)
PY2
    run 4 timeout 60 "$sipline" certify ok/solution.json
    expect_err "/dev/zero: not a regular file, not a problem file"
    ;;

  one_sided)
    # Over an uncertain box the friction cone is certified at the box's corners: its entries
    # claim only their enclosure's lower end ("one_sided": "lower"), said by plan, certify,
    # inspect, --check (which re-derives the field) and the page's data.
    write_problem pay.yaml "boundary: {start_posture: {joint1: -1.2}, end_posture: {joint1: -0.9}}" \
      "constraints:" "  torque_limits: {limits: {joint1: 40, joint2: 20}}" \
      "  contact: {frame: base, friction: 0.7, zmp_x: [-1, 1], zmp_y: [-1, 1]}" \
      "uncertain:" "  payload: [{frame: tip, mass: [0.1, 3.0]}]"
    run 0 "$sipline" plan pay.yaml --out out --progress quiet
    expect_out "^one-sided: [0-9]+ friction entries certified at the box's corners: only the enclosure's lower end bounds the row over the box"
    run 0 "$sipline" inspect pay.yaml
    expect_out "^one-sided: the friction cone \(1 row\) is certified at the box's corners"
    python3 - <<'PY2' || fail "certificate.json: the friction entries are not marked one-sided, or others are"
import json, sys
c = json.load(open("out/certificate.json"))
marked = [e for e in c["entries"] if e.get("one_sided") == "lower"]
others = [e for e in c["entries"] if "one_sided" in e and e["kind"] != "friction"]
sys.exit(0 if marked and all(e["kind"] == "friction" for e in marked) and not others else 1)
PY2
    run 0 "$sipline" certify --check out/certificate.json out/solution.json
    expect_out "^one-sided: "
    python3 - <<'PY2'
import json
c = json.load(open("out/certificate.json"))
for e in c["entries"]:
    e.pop("one_sided", None)
json.dump(c, open("out/unmarked.json", "w"), indent=1)
PY2
    run 1 "$sipline" certify --check out/unmarked.json out/solution.json
    expect_out "entries\[[0-9]+\] \(friction, interval 0\): one_sided '', re-derived 'lower'"
    printf '<html><script>const data = @SIPLINE_VIEW_DATA@;</script></html>\n' >bundle.html
    run 0 "$sipline" view out --bundle bundle.html
    grep -q '"one_sided":"lower"' out/view.html || fail "the page's entries lack one_sided"
    # Without a range (a point mass): both ends claimed, no mark.
    sed -i 's/mass: \[0.1, 3.0\]/mass: [0.5, 0.5]/' pay.yaml
    run 0 "$sipline" plan pay.yaml --out point --progress quiet
    grep -q one_sided point/certificate.json && fail "a certificate without a range marks entries one-sided"
    ;;

  urdf_overflow)
    # URDF numbers whose products overflow the dynamics and postures of 1e100 rad on a continuous
    # joint ended plan, evaluate and certify with an unplaced "TaylorModel: NaN operand": refused
    # at load, at robot.urdf naming the link or joint and its field, or at the posture's key.
    urdf_case() {  # NAME SED-EXPR MESSAGE-REGEX
      sed "$2" "$models/planar_2link.urdf" >"$1.urdf"
      grep -q "1e" "$1.urdf" || fail "could not edit planar_2link.urdf ($1)"
      write_problem "$1.yaml" "boundary: {start_posture: {joint1: -1.2}, end_posture: {joint1: -0.9}}"
      sed -i "s#urdf: .*#urdf: $work/$1.urdf#" "$1.yaml"
      for cmd in "plan $1.yaml --out out --progress quiet" "evaluate $1.yaml" "inspect $1.yaml"; do
        run 4 "$sipline" $cmd
        expect_err "$1\.yaml:2:[0-9]+: key 'robot\.urdf': .*$3"
        grep -q "NaN" err.txt && fail "$1: a NaN reached the message"
      done
      run 4 "$sipline" inspect "$1.urdf"
      expect_err "$3"
    }
    urdf_case mass 's#<mass value="2.0"/>#<mass value="1e200"/>#' \
      "link 'link1': <inertial> field 'mass' must be finite and in \[0, 1e\+06\] kg, got 1e\+200"
    urdf_case inertia 's#iyy="0.06"#iyy="1e300"#' \
      "link 'link1': <inertia> field 'iyy' must be finite, at most 1e\+12 kg m\^2 in magnitude, got 1e\+300"
    urdf_case com 's#<origin xyz="0.3 0 0" rpy="0 0 0"/>#<origin xyz="1e300 0 0" rpy="0 0 0"/>#' \
      "link 'link1': <inertial> <origin> xyz \(1e\+300, 0, 0\) must be finite"
    urdf_case origin 's#<origin xyz="0.6 0 0" rpy="0 0 0"/>#<origin xyz="1e300 0 0" rpy="0 0 0"/>#' \
      "joint 'joint2': <origin> xyz \(1e\+300, 0, 0\) must be finite, each coordinate at most 1e\+06 m"
    urdf_case limit 's#lower="-3.14159" upper="3.14159" effort="100"#lower="-1e300" upper="1e300" effort="100"#' \
      "joint 'joint1': <limit> lower -1e\+300 and upper 1e\+300 must be within \[-1e\+06, 1e\+06\]"
    # A posture of 1e100 rad on a continuous joint: at its key, line and column.
    sed '0,/type="revolute"/s//type="continuous"/' "$models/planar_2link.urdf" >cont.urdf
    for key in start_posture end_posture; do
      write_problem "$key.yaml" "boundary: {$key: {joint1: 1e100}}"
      sed -i "s#urdf: .*#urdf: $work/cont.urdf#" "$key.yaml"
      run 4 "$sipline" plan "$key.yaml" --out out --progress quiet
      expect_err "$key\.yaml:6:[0-9]+: key 'boundary\.$key\.joint1': 1e\+100 is out of range: a joint position is at most 1e\+06 in magnitude"
    done
    write_problem guess.yaml "initial_guess: {postures: [{at: 0.5, posture: {joint1: 1e100}}]}"
    sed -i "s#urdf: .*#urdf: $work/cont.urdf#" guess.yaml
    run 4 "$sipline" evaluate guess.yaml
    expect_err "guess\.yaml:6:[0-9]+: key 'initial_guess\.postures\[0\]\.posture\.joint1': 1e\+100 is out of range"
    ;;

  ceres_quiet)
    # Ceres logs each failed inner solve through glog ("E20261225 05:40:48.364460 15971
    # trust_region_minimizer.cc:71] Terminating: Residual and Jacobian evaluation failed.");
    # sipline shows glog's fatal messages only. A plan started from a motion whose dynamics
    # overflow (a control point of 1e200 on a continuous joint) makes every residual evaluation
    # fail: stderr has no glog line, and the plan still reports its status. (With glog's default
    # level, FLAGS_minloglevel set back to 0 in gdb, the same command printed 30 such lines.)
    sed '0,/type="revolute"/s//type="continuous"/' "$models/planar_2link.urdf" >cont.urdf
    write_problem cont.yaml "boundary: {start_posture: {joint1: -1.2}, end_posture: {joint1: -0.9}}"
    sed -i "s#urdf: .*#urdf: $work/cont.urdf#" cont.yaml
    run 0 "$sipline" plan cont.yaml --out good --progress quiet
    python3 - <<'PY2'
import json
s = json.load(open("good/solution.json"))
s["control_points"][0][4] = 1e200
json.dump(s, open("wild.json", "w"), indent=1)
PY2
    run "1|2|3" "$sipline" plan cont.yaml --out wild --start wild.json --progress quiet
    expect_out "^status: "
    grep -Eq "^[IWEF][0-9]{4,8} [0-9:.]+ +[0-9]+ [^ ]+:[0-9]+\]" err.txt && fail "glog lines on stderr"
    grep -q "Terminating" err.txt && fail "Ceres' termination message on stderr"
    ;;

  message_places)
    # Each message at the key that is wrong, numbers in their shortest round-trip form.
    write_problem end.yaml "boundary:" "  start_posture: {joint1: 0.1}" "  end_posture: {joint1: 9}"
    run 4 "$sipline" plan end.yaml --out out --progress quiet
    expect_err "end\.yaml:[0-9]+:[0-9]+: key 'boundary\.end_posture': end posture of joint 'joint1' \(9\) is outside its limits \[-3\.14159, 3\.14159\]"
    write_problem start.yaml "boundary:" "  start_posture: {joint1: 9}"
    run 4 "$sipline" plan start.yaml --out out --progress quiet
    expect_err "key 'boundary\.start_posture': start posture of joint 'joint1' \(9\) is outside its limits \[-3\.14159, 3\.14159\]"
    grep -Eq "[0-9]\.[0-9]{6}\b" err.txt && fail "a number printed with %f"
    # A mimic joint held outside its limits: the URDF's fault, at robot.urdf (not robot.root).
    sed 's#<child link="link2"/>#<child link="link2"/>\n    <mimic joint="joint1" multiplier="0" offset="5"/>#' \
      "$models/planar_2link.urdf" >mimic.urdf
    write_problem mimic.yaml
    sed -i "s#urdf: .*#urdf: $work/mimic.urdf#" mimic.yaml
    run 4 "$sipline" plan mimic.yaml --out out --progress quiet
    expect_err "mimic\.yaml:2:[0-9]+: key 'robot\.urdf': mimic joint 'joint2' is held at 5 \(multiplier 0\), outside its limits \[-3\.14159, 3\.14159\]"
    ;;

  *)
    echo "unknown case '$case_name'" >&2
    exit 1
    ;;
esac

exit $status
