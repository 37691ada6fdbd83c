#!/usr/bin/env bash
# Checks of the autopilot and mission tools that need more than an exit code and a pattern.
#   closed_loop_checks.sh BIN_DIR REPO_ROOT CASE
# Cases:
#   same-vehicle    --vehicle data/vehicles/fang2021.json gives stdout and CSV byte for byte
#                   equal to the default (the paper's robot), for autopilot and mission
#   wide-vehicle    a vehicle file with the left/right propellers twice as far apart: the
#                   allocation uses its thrusters, so the same yaw moment takes half the
#                   left/right difference, and the closed loop (placed on the same model) swims
#                   the same path: poses equal to 1e-7, (F_L - F_R) halved
#   no-heave        a vehicle file whose vertical propellers push ahead: autopilot exits 2
#                   naming --vehicle and the depth channel (six-DOF), and runs the planar
#                   model, whose channels (speed, heading) the thrusters still produce
#   lag-limit       lagged thrust: the delivered thrust of the CSV stays within --max-thrust and
#                   reaches it (the speed and heading steps saturate the actuators)
#   propeller-limit propellers: with --max-thrust F the delivered thrust stays within what n_max
#                   gives at zero inflow, F ahead and F K_T,astern(0) / K_T(0) astern (the
#                   inflow of a robot moving ahead only lowers it: K_T(J) = 0.46 - 0.27 J -
#                   0.14 J^2), while the same run with the default limit (13.5 N) goes beyond F
# Exit 0: pass; 1: fail.
set -u
bin=$(cd "$1" && pwd) root=$(cd "$2" && pwd) case=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/lumbricus_closed_loop.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $*" >&2; exit 1; }
run() { echo "+ $*" >&2; "$@" || fail "exit code $? from: $*"; }

# The largest and smallest delivered thrust (CSV columns F_L..F_B, 14-17) of a CSV.
thrust_range() {
  awk -F, 'NR == 1 { if ($14 != "F_L" || $17 != "F_B") { print "bad header"; exit 1 } next }
    { for (i = 14; i <= 17; ++i) { if (n++ == 0 || $i > hi) hi = $i; if (n == 1 || $i < lo) lo = $i } }
    END { printf "%.12g %.12g\n", lo, hi }' "$1"
}
# check_within LO HI A B REL: A <= LO and HI <= B to REL (relative), and B or A is reached to 1 %.
check_within() {
  awk -v lo="$1" -v hi="$2" -v a="$3" -v b="$4" -v rel="$5" 'BEGIN {
    if (lo < a + rel * a - 1e-12 || hi > b + rel * b + 1e-12) { print "outside [" a ", " b "]: " lo " .. " hi; exit 1 }
    if (hi < 0.99 * b && lo > 0.99 * a) { print "never reaches the limits: " lo " .. " hi; exit 1 }
    print "within [" a ", " b "] and reaching them: " lo " .. " hi }'
}

case "$case" in
  same-vehicle)
    run "$bin/autopilot" --heading 30 --depth 1 --speed 0.3 --duration 30 --noise 7 \
      --current 0,0.1,0 --csv a.csv >a.out
    run "$bin/autopilot" --heading 30 --depth 1 --speed 0.3 --duration 30 --noise 7 \
      --current 0,0.1,0 --csv b.csv --vehicle "$root/data/vehicles/fang2021.json" >b.out
    sed -i 's/csv: [ab]\.csv//' a.out b.out
    cmp a.out b.out || fail "autopilot: stdout differs with --vehicle fang2021.json"
    cmp a.csv b.csv || fail "autopilot: CSV differs with --vehicle fang2021.json"
    run "$bin/mission" --waypoints "5,0,1;5,5,1" --duration 80 --csv c.csv >c.out
    run "$bin/mission" --waypoints "5,0,1;5,5,1" --duration 80 --csv d.csv \
      --vehicle "$root/data/vehicles/fang2021.json" >d.out
    sed -i 's/csv: [cd]\.csv//' c.out d.out
    cmp c.out d.out || fail "mission: stdout differs with --vehicle fang2021.json"
    cmp c.csv d.csv || fail "mission: CSV differs with --vehicle fang2021.json"
    [ "$(grep -c '' a.csv)" -gt 100 ] || fail "autopilot CSV too short"
    echo "identical: $(grep -c '' a.csv) and $(grep -c '' c.csv) CSV lines"
    ;;
  wide-vehicle)
    sed 's/0\.0725/0.145/g' "$root/data/vehicles/fang2021.json" >wide.json
    grep -q '"position": \[0.0, 0.145, 0.0\]' wide.json || fail "wide.json: no propeller moved"
    run "$bin/autopilot" --heading 30 --depth 1 --speed 0.3 --duration 60 --noise 3 --csv a.csv >/dev/null
    run "$bin/autopilot" --heading 30 --depth 1 --speed 0.3 --duration 60 --noise 3 --csv b.csv \
      --vehicle wide.json >/dev/null
    paste -d, a.csv b.csv | awk -F, 'NR == 1 { n = NF / 2; next }
      { for (i = 2; i <= 13; ++i) { d = $i - $(i + n); if (d < 0) d = -d; if (d > pose) pose = d }
        d = ($14 - $15) - 2 * ($(14 + n) - $(15 + n)); if (d < 0) d = -d; if (d > diff) diff = d
        s = $14 - $15; if (s < 0) s = -s; if (s > big) big = s }
      END { printf "largest pose difference %g, largest F_L - F_R %g, off by %g\n", pose, big, diff
        exit !(pose < 1e-7 && diff < 1e-7 && big > 0.01) }' || fail "the wide vehicle's run"
    ;;
  no-heave)
    sed 's/"direction": \[0.0, 0.0, 1.0\]/"direction": [1.0, 0.0, 0.0]/' \
      "$root/data/vehicles/fang2021.json" >ahead.json
    grep -q '"direction": \[0.0, 0.0, 1.0\]' ahead.json && fail "ahead.json: a vertical thruster left"
    "$bin/autopilot" --heading 10 --vehicle ahead.json >out.txt 2>err.txt
    rc=$?
    cat err.txt
    [ "$rc" -eq 2 ] || fail "exit code $rc, expected 2"
    grep -q "^autopilot: --vehicle: .*cannot produce the depth channel (heave force Z) at all" err.txt ||
      fail "the refusal does not name --vehicle and the depth channel"
    run "$bin/autopilot" --model planar --heading 10 --vehicle ahead.json --duration 60
    ;;
  lag-limit)
    run "$bin/autopilot" --model planar --heading 90 --speed 0.3 --actuators lag \
      --time-constant 0.3 --max-thrust 1 --duration 60 --csv lag.csv
    read -r lo hi < <(thrust_range lag.csv)
    check_within "$lo" "$hi" -1 1 1e-9 || fail "lagged thrust"
    ;;
  propeller-limit)
    run "$bin/autopilot" --model planar --heading 90 --speed 0.3 --actuators propeller \
      --max-thrust 0.5 --duration 60 --csv prop.csv
    read -r lo hi < <(thrust_range prop.csv)
    astern=$(awk 'BEGIN { printf "%.12g", -0.5 * 0.28 / 0.46 }')
    awk -v lo="$lo" -v hi="$hi" -v a="$astern" 'BEGIN {
      if (lo < a * (1 + 1e-9) || hi > 0.5 * (1 + 1e-9)) { print "outside [" a ", 0.5]: " lo " .. " hi; exit 1 }
      print "within [" a ", 0.5]: " lo " .. " hi }' || fail "propeller thrust"
    run "$bin/autopilot" --model planar --heading 90 --speed 0.3 --actuators propeller \
      --duration 60 --csv free.csv
    read -r lo hi < <(thrust_range free.csv)
    awk -v hi="$hi" 'BEGIN { if (!(hi > 0.6)) { print "the default limit never exceeds 0.6 N: " hi; exit 1 }
      print "default limit: up to " hi " N" }' || fail "propeller thrust without --max-thrust"
    ;;
  *) fail "unknown case '$case'" ;;
esac
echo PASS
