#!/usr/bin/env python3
"""Checks a real-time run's duplicates per receiving hop against what the DTN
model predicts from the emulated loss and the kills.

Usage: duplicate_bound.py RUN_DIR RECEIVER:SENDER,...:LOSS:KILLS ...

For each receiving hop (its senders, the loss p on their links, KILLS: how
often it or one of its senders was killed and restarted), from
RUN_DIR/summary.json's per-agent counters:

  duplicates(RECEIVER) <= 2 * n * p / (1 - p)
                          + KILLS * (senders * PROBES + sum of the senders' peak_held)

- Loss: a transmission that arrives but whose ack is lost comes again. Per
  bundle the hop makes 1/(1-p)^2 transmissions on average, (1-p) of them
  arrive, so 1/(1-p) - 1 = p/(1-p) duplicates; n is the bundles the receiver
  took (its senders' generated bundles: one report each). Twice that allows
  for the scatter (acks cover several bundles, so they are lost together).
- A kill: each link into the killed hop is silent until it answers again and
  gets one probe per backed-off timeout (the first one RTO after the bundle
  went, then gaps of 1, 2, 4 ... 64 RTO, then every 64 RTO; RTO >= 2 steps):
  8 probes take 128 RTO, so a downtime under 1,000 steps (10 s of wall time
  at rate 50, dt 0.5) holds at most 8 + (500 - 128) / 64 < PROBES = 14 of
  them, each replayed to the restarted hop as a duplicate. And each bundle its senders held may come
  once more: its ack died with the hop, or the restarted hop took it from the
  replay while the sender was out of range and dropped the ack. A killed
  sender resumes after its last committed step and drops acks stamped
  before it (a late one among them), so its bundles in flight go once more:
  again at most what it held. (Both allowances for either kind of kill.)

Before the silent-link probe (every bundle resent at each of its own
timeouts) fault_run_realtime_kill dropped 127-350 duplicates at the gateway
alone, 283-809 in all (four runs).
"""
import json
import sys

PROBES = 14


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(f"{argv[1]}/summary.json") as f:
        agents = json.load(f)["agents"]
    ok = True
    for spec in argv[2:]:
        receiver, senders, loss, kills = spec.split(":")
        senders = senders.split(",")
        p, kills = float(loss), int(kills)
        missing = [a for a in [receiver] + senders if a not in agents]
        if missing:
            print(f"FAIL: no agent {', '.join(missing)} in the summary", file=sys.stderr)
            return 1
        n = agents[receiver]["duplicates_dropped"]
        bundles = sum(agents[s]["transmissions"] - agents[s]["retransmissions"] for s in senders)
        from_loss = 2 * bundles * p / (1 - p)
        from_kills = kills * (len(senders) * PROBES + sum(agents[s]["peak_held"] for s in senders))
        bound = from_loss + from_kills
        verdict = "ok" if n <= bound else "FAIL"
        print(f"  {receiver}: {n} duplicates from {','.join(senders)}; bound {bound:.0f} "
              f"(loss {from_loss:.1f} + kills {from_kills}) {verdict}")
        ok = ok and n <= bound
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
