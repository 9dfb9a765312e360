#!/usr/bin/env python3
"""Captures the RTPS messages seen on one network interface, or on every
interface of the namespace ("all": the ports of a `covernet run --netns`
bridge, where forwarded frames pass; br0 itself sees none) until SIGINT/SIGTERM, then says whether a known plaintext
occurs in any of them (rtps_frames.py reads them): prints "messages N", "found K" (messages holding it)
and writes the count of messages to OUT (so a test can wait for traffic).
Needs CAP_NET_RAW (netns_run.sh's user namespace gives it).

usage: rtps_capture.py INTERFACE NEEDLE_HEX OUT
"""
import sys

from rtps_frames import rtps_messages


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    interface, needle, out = sys.argv[1], bytes.fromhex(sys.argv[2]), sys.argv[3]
    messages, found = 0, 0
    for _, _, rtps in rtps_messages(interface):
        messages += 1
        found += needle in rtps
        if messages % 50 == 1:
            with open(out, "w") as f:
                f.write("%d\n" % messages)
    with open(out, "w") as f:
        f.write("%d\n" % messages)
    print("messages %d" % messages)
    print("found %d" % found)


if __name__ == "__main__":
    main()
