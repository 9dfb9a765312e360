#!/usr/bin/env python3
"""Captures the RTPS messages seen on one network interface, or on every
interface of the namespace ("all": the ports of a `covernet run --netns`
bridge, where forwarded frames pass; br0 itself sees none) until SIGINT/SIGTERM, then says whether a known plaintext
occurs in any of them: prints "messages N", "found K" (messages holding it)
and writes the count of messages to OUT (so a test can wait for traffic).
Needs CAP_NET_RAW (netns_run.sh's user namespace gives it).

usage: rtps_capture.py INTERFACE NEEDLE_HEX OUT
"""
import signal
import socket
import sys

ETH_P_ALL = 0x0003


def rtps_payload(frame):
    """The UDP payload of an IPv4 frame if it is an RTPS message."""
    if len(frame) < 14 + 20 + 8 or frame[12:14] != b"\x08\x00":
        return None
    ip = frame[14:]
    ihl = (ip[0] & 0x0F) * 4
    if ip[9] != 17:
        return None
    payload = ip[ihl + 8:]
    return payload if payload[:4] == b"RTPS" else None


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    interface, needle, out = sys.argv[1], bytes.fromhex(sys.argv[2]), sys.argv[3]
    sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(ETH_P_ALL))
    if interface != "all":
        sock.bind((interface, 0))
    sock.settimeout(0.2)
    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.append(True))
    messages, found = 0, 0
    while not stop:
        try:
            frame, addr = sock.recvfrom(65535)
        except (socket.timeout, InterruptedError):
            continue
        if addr[2] == socket.PACKET_OUTGOING:  # a bridge forwards each frame: look at its entry only
            continue
        rtps = rtps_payload(frame)
        if rtps is None:
            continue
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
