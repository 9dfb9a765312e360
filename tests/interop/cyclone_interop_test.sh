#!/usr/bin/env bash
# Usage: cyclone_interop_test.sh BIN_DIR CYCLONE_READER CYCLONE_CONFIG SCENARIO
# Must run inside netns_run.sh. A Cyclone DDS subscriber (tests/interop/
# cyclone_mscr_reader.c, configured by CYCLONE_CONFIG) reads covernet/mscr_status
# of a running plain-mode lockstep mission: it discovers Fast DDS's
# participants, decodes the samples, and every row it prints is a row of the
# run's mscr.csv, the last one included; the run still equals `covernet sim`.
# Then the same reader beside a `--secure` run of the same mission (DDS
# Security, keys from `covernet security init`) reads nothing, and that run
# equals `covernet sim` too.
set -euo pipefail
bin=$1; reader=$2; config=$3; scenario=$4
source "$(dirname "${BASH_SOURCE[0]}")/../integration/lib.sh"
domain=17

echo "== sim (the reference)"
"$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null

echo "== Cyclone DDS reads covernet/mscr_status of a lockstep run"
CYCLONEDDS_URI="file://$config" "$reader" $domain > "$work/read.csv" 2> "$work/reader.err" &
cyclone=$!
wait_while_running $cyclone 30 "the Cyclone reader's start" count_in "reading covernet/mscr_status" "$work/reader.err" 1
# The ground station keeps its status writer while it lingers, so a reader
# whose discovery of it completes only after a short mission still gets the
# final value (transient local); run == sim makes sim's last row the one due.
"$bin/covernet" run "$scenario" --domain $domain --out "$work/run" --dashboard-linger 20 -q > /dev/null \
  2> "$work/run.err" &
launcher=$!
last=$(tail -n 1 "$work/sim/mscr.csv")
wait_while_running $cyclone 60 "the final MSCR row ($last) at the Cyclone reader" grep -Fqx -- "$last" "$work/read.csv"
status=0
wait $launcher || status=$?
[[ $status -eq 0 ]] || { cat "$work/run.err"; fail "run exited $status"; }
check_delivery "$work/run"
cmp "$work/sim/mscr.csv" "$work/run/mscr.csv" || fail "run's mscr.csv differs from sim's"
kill -TERM $cyclone
wait $cyclone || fail "the Cyclone reader exited $?: $(cat "$work/reader.err")"

rows=$(wc -l < "$work/read.csv")
# The status topic keeps the latest value (KEEP_LAST 1): a reader whose discovery
# of the ground station completes late gets that one only, so one row suffices.
[[ $rows -ge 1 ]] || fail "the Cyclone reader read nothing"
unknown=$(grep -Fvxc -f "$work/run/mscr.csv" "$work/read.csv" || true)
[[ $unknown -eq 0 ]] || { grep -Fvx -f "$work/run/mscr.csv" "$work/read.csv" | head -n 5; fail "$unknown rows read are no row of mscr.csv"; }
[[ "$(tail -n 1 "$work/read.csv")" == "$last" ]] || fail "the last row read is not mscr.csv's last"
echo "  Cyclone read $rows samples of covernet/mscr_status, each a row of mscr.csv, the last one $last"

echo "== the same reader beside a --secure run reads nothing"
"$bin/covernet" security init "$work/keys" --scenario "$scenario" > /dev/null
CYCLONEDDS_URI="file://$config" "$reader" $domain > "$work/secure-read.csv" 2> "$work/secure-reader.err" &
cyclone=$!
wait_while_running $cyclone 30 "the Cyclone reader's start" count_in "reading covernet/mscr_status" "$work/secure-reader.err" 1
status=0
"$bin/covernet" run "$scenario" --secure "$work/keys" --domain $domain --out "$work/secure" -q > /dev/null \
  2> "$work/secure-run.err" || status=$?
[[ $status -eq 0 ]] || { cat "$work/secure-run.err"; fail "secure run exited $status"; }
check_delivery "$work/secure"
cmp "$work/sim/mscr.csv" "$work/secure/mscr.csv" || fail "the secure run's mscr.csv differs from sim's"
# The plain run above showed this reader gets the status within a run's
# length; the secure run's participants never accept it.
kill -TERM $cyclone
wait $cyclone || fail "the Cyclone reader exited $?: $(cat "$work/secure-reader.err")"
[[ ! -s "$work/secure-read.csv" ]] || fail "the Cyclone reader read $(wc -l < "$work/secure-read.csv") rows of a --secure run"
echo "  Cyclone read nothing of the --secure run (whose mscr.csv equals sim's)"
echo "PASS"
