"""The RTPS messages seen on a network interface, for the capture scripts
(rtps_capture.py here, tests/bench/rtps_census.py). "all" listens on every
interface of the namespace: the ports of a `covernet run --netns` bridge,
where forwarded frames pass (br0 itself sees none). A frame the bridge
forwards enters one port and leaves another; only its entry is yielded.
Needs CAP_NET_RAW.
"""
import signal
import socket

ETH_P_ALL = 0x0003


def rtps_payload(frame):
    """(source, destination, UDP payload) of an IPv4 frame that carries an RTPS message, else None."""
    if len(frame) < 14 + 20 + 8 or frame[12:14] != b"\x08\x00":
        return None
    ip = frame[14:]
    ihl = (ip[0] & 0x0F) * 4
    if ip[9] != 17:  # UDP only
        return None
    payload = ip[ihl + 8:]
    if payload[:4] != b"RTPS":
        return None
    return socket.inet_ntoa(ip[12:16]), socket.inet_ntoa(ip[16:20]), payload


def rtps_messages(interface):
    """Yields (source, destination, RTPS message) until SIGINT or SIGTERM arrives."""
    sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(ETH_P_ALL))
    if interface != "all":
        sock.bind((interface, 0))
    sock.settimeout(0.2)  # so a signal is noticed within 0.2 s
    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.append(True))
    while not stop:
        try:
            frame, addr = sock.recvfrom(65535)
        except (socket.timeout, InterruptedError):
            continue
        if addr[2] == socket.PACKET_OUTGOING:
            continue
        parsed = rtps_payload(frame)
        if parsed is not None:
            yield parsed
