#!/usr/bin/env python3
"""Counts RTPS submessages (DATA, HEARTBEAT, ACKNACK, ...) seen on one network
interface (or every interface of the namespace: "all") until SIGINT/SIGTERM, then prints a JSON census: per submessage kind,
and per (source address, destination address) pair, with the pair's totals.

Used by tests/bench/swarm_control_traffic.py inside the switch namespace of
`covernet run --netns`, where every participant talks UDP across one bridge,
so the count is all of the mission's DDS traffic. A frame the bridge forwards
is seen entering one port and leaving another: only the entry is counted.
Needs CAP_NET_RAW.

usage: rtps_census.py INTERFACE OUT.json
"""
import json
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "integration"))
from rtps_frames import rtps_messages  # noqa: E402

KINDS = {0x01: "PAD", 0x06: "ACKNACK", 0x07: "HEARTBEAT", 0x08: "GAP", 0x09: "INFO_TS",
         0x0C: "INFO_SRC", 0x0D: "INFO_REPLY_IP4", 0x0E: "INFO_DST", 0x0F: "INFO_REPLY",
         0x12: "NACK_FRAG", 0x13: "HEARTBEAT_FRAG", 0x15: "DATA", 0x16: "DATA_FRAG"}


def submessages(rtps):
    """Yields the kind of each submessage of one RTPS message."""
    pos = 20  # "RTPS", version, vendor, GUID prefix
    while pos + 4 <= len(rtps):
        kind, flags = rtps[pos], rtps[pos + 1]
        length = struct.unpack("<H" if flags & 1 else ">H", rtps[pos + 2:pos + 4])[0]
        yield KINDS.get(kind, "0x%02x" % kind)
        if length == 0:  # "to the end of the message" (the last submessage)
            return
        pos += 4 + length


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    interface, out = sys.argv[1], sys.argv[2]
    kinds, pairs, packets = {}, {}, 0
    for src, dst, rtps in rtps_messages(interface):
        packets += 1
        pair = pairs.setdefault(src + ">" + dst, {})
        for kind in submessages(rtps):
            kinds[kind] = kinds.get(kind, 0) + 1
            pair[kind] = pair.get(kind, 0) + 1
    with open(out, "w") as f:
        json.dump({"interface": interface, "rtps_packets": packets, "submessages": kinds,
                   "pairs": pairs}, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
