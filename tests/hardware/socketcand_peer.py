"""A CAN tool on the virtual bus through python-can's socketcand interface
(an implementation we did not write), decoding and encoding frames from
docs/can-protocol.md on its own.

usage: socketcand_peer.py PORT COUNT OUT
  Receives COUNT command frames (PGN 0xEF00, host 0x27 -> gateway 0x80),
  checks each CRC, writes "counter enable stop index d0 d1 ..." lines to OUT,
  then injects one status frame (gateway -> all) and exits.
"""
import sys

import can


def crc8_sae_j1850(data):
    crc = 0xFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def frame_crc(can_id, first_seven):
    return crc8_sae_j1850(list(can_id.to_bytes(4, "little")) + list(first_seven))


def main():
    port, count, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    bus = can.Bus(interface="socketcand", host="127.0.0.1", port=port, channel="can0")
    command_id = (3 << 26) | (0xEF << 16) | (0x80 << 8) | 0x27
    lines = []
    while len(lines) < count:
        m = bus.recv(timeout=5.0)
        if m is None:
            sys.exit("no frame within 5 s")
        if m.arbitration_id != command_id:
            continue
        d = list(m.data)
        if len(d) != 8 or frame_crc(m.arbitration_id, d[:7]) != d[7]:
            sys.exit("bad command frame %r" % m)
        drive = [b - 256 if b > 127 else b for b in d[1:7]]
        lines.append(" ".join(str(v) for v in
                              [d[0] & 0x0F, (d[0] >> 4) & 1, (d[0] >> 5) & 1, d[0] >> 6] + drive))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    # Status: state enabled (2), fault 7, echoed counter 9, saturated 0x05, stalled 0x02.
    status_id = (3 << 26) | (0xFF10 << 8) | 0x80
    payload = [2, 7, 9, 0x05, 0x02, 0xFF, 0xFF]
    bus.send(can.Message(arbitration_id=status_id, is_extended_id=True,
                         data=payload + [frame_crc(status_id, payload)]))
    bus.shutdown()


if __name__ == "__main__":
    main()
