#!/usr/bin/env bash
# Usage: realtime_loss_test.sh BIN_DIR LOSSY_SCENARIO LOSS_FREE_SCENARIO SEEDS RATE...
# Must run inside netns_run.sh (it starts DDS processes). Real time with
# *emulated* link loss (links.*.loss): the DTN model's own loss, the one whose
# retransmissions a model predicts (real packet loss under --netns is repaired
# by DDS below the hops, so the hops' resends there follow DDS's repair times,
# not a formula in the loss; and its runs take several times longer).
#
# The model: a hop with loss p on its bundles and on its custody acks resends
# a bundle until one transmission gets through and its ack comes back, each
# transmission independently with probability q = (1 - p)^2 (an ack answers
# only a transmission that arrived). Transmissions per bundle are geometric:
# mean 1/q, so resends per bundle 1/(1 - p)^2 - 1 (1.04 at p = 0.3), variance
# (1 - q)/q^2. Summed over the scenario's lossy hops this is the expected
# retransmissions per delivered report, whatever the rate.
#
# For SEEDS seeds (the scenario's seed replaced) at each RATE the test runs
# LOSSY_SCENARIO in real time and checks that retransmissions / deliveries
#   - averaged over the seeds is within [0.8, 1.25] x the model at every rate
#     (a run's ratio scatters by about 0.2 x the model, so the mean of 8
#     seeds has a standard error near 0.07 x: the band is about 3 of them;
#     contact edges add a little on top), and so is `covernet sim`'s average
#     over the same seeds (lockstep: the same model without any timing);
#   - does not grow with the rate: the highest rate's average is at most
#     1.25 x the lowest rate's (fixed 2-step timeouts grew it 5x from 50 to 200);
#   - in each single run is within [0.4, 2] x the model;
# and that LOSS_FREE_SCENARIO at each rate retransmits under 5 % of its
# deliveries (realtime_run_ends' bound: 0 on a quiet machine) when the run
# kept up (schedule_lag.kept_up: p99 lag under one step); a run that fell
# behind is reported, not checked: its steps lag the round trips, and issue
# 16 promises next to no retransmissions only at a rate the processes keep
# up with (7 of 84 seen at rate 100 with load average 18 on 2 cores). Every run must deliver every report. Prints each run's figures
# and each rate's mean +- standard error (docs/BENCHMARKS.md, "Real time").
set -euo pipefail
bin=$1; lossy=$2; loss_free=$3; seeds=$4; shift 4; rates=("$@")
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
[[ ${#rates[@]} -ge 1 && $seeds -ge 2 ]] || { echo "need two seeds or more and a rate" >&2; exit 2; }

# The lossy hops' p, from links: {hop: {loss: p}, ...}; the model sums them.
model=$(sed -nE 's/^ +[a-z_]+: \{loss: ([0-9.]+)\}.*/\1/p' "$lossy" |
  awk '{ m += 1 / ((1 - $1) ^ 2) - 1 } END { printf "%.4f", m }')
awk -v m="$model" 'BEGIN { exit !(m > 0.5) }' || fail "$lossy: no lossy hops found (model $model)"
echo "  model: $model retransmissions per delivered report"

with_seed() { sed -E "s/^seed: [0-9]+/seed: $2/" "$1" > "$3"; grep -q "^seed: $2\$" "$3" || fail "no seed line in $1"; }
ratio() { awk -v r="$(field "$1" retransmissions)" -v d="$(field "$1" delivered)" 'BEGIN { printf "%.4f\n", r / d }'; }
# mean_se FILE: mean and standard error of the numbers in FILE, one per line.
mean_se() { awk '{ s += $1; q += $1 * $1; n++ } END { m = s / n; v = (q - n * m * m) / (n - 1); if (v < 0) v = 0;
  printf "%.4f %.4f\n", m, sqrt(v / n) }' "$1"; }
within() { awk -v x="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(x >= lo && x <= hi) }'; }

for seed in $(seq 1 "$seeds"); do
  with_seed "$lossy" "$seed" "$work/lossy-$seed.yaml"
  "$bin/covernet" sim "$work/lossy-$seed.yaml" --out "$work/sim-$seed" -q > /dev/null
  check_delivery "$work/sim-$seed" > /dev/null
  ratio "$work/sim-$seed" >> "$work/sim.ratios"
done
read -r sim_mean sim_se < <(mean_se "$work/sim.ratios")
echo "  sim: retransmissions per delivery $sim_mean +- $sim_se over $seeds seeds"
within "$sim_mean" "$(awk -v m="$model" 'BEGIN { print 0.8 * m }')" "$(awk -v m="$model" 'BEGIN { print 1.25 * m }')" \
  || fail "sim: $sim_mean retransmissions per delivery, model $model (band 0.8-1.25 x)"

for rate in "${rates[@]}"; do
  for seed in $(seq 1 "$seeds"); do
    dir=$work/rt-$rate-$seed
    t0=$SECONDS
    timeout 240 "$bin/covernet" run "$work/lossy-$seed.yaml" --out "$dir" --mode realtime --rate "$rate" -q \
      > /dev/null 2> "$work/err" || { cat "$work/err"; fail "rate $rate seed $seed: launcher failed"; }
    check_delivery "$dir" > /dev/null
    r=$(ratio "$dir")
    echo "  rate $rate seed $seed: $(field "$dir" retransmissions) retransmissions, $(field "$dir" duplicates_dropped) duplicates for $(field "$dir" delivered) deliveries ($r per delivery), $((SECONDS - t0)) s wall"
    within "$r" "$(awk -v m="$model" 'BEGIN { print 0.4 * m }')" "$(awk -v m="$model" 'BEGIN { print 2 * m }')" \
      || fail "rate $rate seed $seed: $r retransmissions per delivery, model $model (band 0.4-2 x)"
    echo "$r" >> "$work/rate-$rate.ratios"
  done
  read -r mean se < <(mean_se "$work/rate-$rate.ratios")
  echo "  rate $rate: retransmissions per delivery $mean +- $se (model $model)"
  within "$mean" "$(awk -v m="$model" 'BEGIN { print 0.8 * m }')" "$(awk -v m="$model" 'BEGIN { print 1.25 * m }')" \
    || fail "rate $rate: mean $mean retransmissions per delivery, model $model (band 0.8-1.25 x)"

  dir=$work/free-$rate
  timeout 240 "$bin/covernet" run "$loss_free" --out "$dir" --mode realtime --rate "$rate" -q > /dev/null 2> "$work/err" \
    || { cat "$work/err"; fail "loss-free rate $rate: launcher failed"; }
  check_delivery "$dir" > /dev/null
  retx=$(field "$dir" retransmissions); delivered=$(field "$dir" delivered)
  kept_up=$(sed -nE 's/^    "kept_up": (true|false),?$/\1/p' "$dir/summary.json")
  p99=$(sed -nE 's/^    "p99_ms": ([0-9.e+-]+),?$/\1/p' "$dir/summary.json")
  echo "  rate $rate loss-free: $retx retransmissions for $delivered deliveries (kept up: $kept_up, p99 lag $p99 ms)"
  [[ $kept_up == true || $kept_up == false ]] || fail "loss-free rate $rate: no schedule_lag.kept_up in summary.json"
  if [[ $kept_up == true ]]; then
    [[ $((retx * 100)) -lt $((delivered * 5)) ]] \
      || fail "loss-free rate $rate: $retx retransmissions for $delivered deliveries (bound: under 5 %)"
  else
    echo "  (not kept up: steps lagged more than a round trip's timeout, so the bound does not apply to this run)"
  fi
done

low=$(mean_se "$work/rate-${rates[0]}.ratios" | cut -d' ' -f1)
high=$(mean_se "$work/rate-${rates[-1]}.ratios" | cut -d' ' -f1)
awk -v h="$high" -v l="$low" 'BEGIN { exit !(h <= 1.25 * l) }' \
  || fail "retransmissions grow with the rate: $high per delivery at rate ${rates[-1]}, $low at ${rates[0]}"
echo "PASS"
