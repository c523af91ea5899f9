"""The lockstep cycle as python-can's socketcand interface runs it.

usage: /usr/bin/python3 bench/socketcand_python_bench.py TELECOSIM [CYCLES]

Starts `TELECOSIM vbus PATH --socketcand 0` and `TELECOSIM ecu --bus unix:PATH`
(lockstep), then plays the host with python-can 4.1 (Debian python3-can):
two command frames and a SYNC per cycle, one `send` each, then waits for the
ECU's answer, which ends with the winch encoder's heartbeat (0x712). Prints
the mean cycle time with python-can's own socket (Nagle on: it never sets
TCP_NODELAY) and with TCP_NODELAY set on that socket afterwards.
"""
import os
import re
import socket
import subprocess
import sys
import tempfile
import time

import can


def command_frames(counter):
    """Two command frames of one cycle (their contents do not matter here:
    the ECU answers every SYNC, and the cycle's cost is the transport's)."""
    return [can.Message(arbitration_id=0x0CEF8027, is_extended_id=True,
                        data=[counter | (index << 6)] + [0] * 7) for index in (0, 1)]


def cycles(bus, count):
    sync = can.Message(arbitration_id=0x080, is_extended_id=False, data=[])
    times = []
    for i in range(count + 20):
        start = time.perf_counter()
        for m in command_frames(i % 16):
            bus.send(m)
        bus.send(sync)
        while True:
            m = bus.recv(timeout=5.0)
            if m is None:
                sys.exit("no answer from the ECU")
            if os.environ.get("DEBUG"):
                print(m)
            if m.arbitration_id == 0x712:  # python-can 4.1 marks every socketcand id extended
                break
        if i >= 20:
            times.append(time.perf_counter() - start)
    return sum(times) / len(times) * 1e3


def main():
    telecosim = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "bus.sock")
        vbus = subprocess.Popen([telecosim, "vbus", path, "--socketcand", "0"],
                                stderr=subprocess.PIPE, text=True)
        try:
            # vbus says where it listens once it does (the unix socket is
            # listening by then too): explicit readiness.
            port = None
            for line in vbus.stderr:
                found = re.search(r"127\.0\.0\.1:(\d+)", line)
                if found:
                    port = int(found.group(1))
                    break
            bus = can.Bus(interface="socketcand", host="127.0.0.1", port=port, channel="vcan0")
            ecu = subprocess.Popen([telecosim, "ecu", "--bus", "unix:" + path, "--step", "0.01"])
            try:
                # The ECU announces itself with its encoders' boot-up.
                while True:
                    m = bus.recv(timeout=30.0)
                    if m is None:
                        sys.exit("the ECU never came up")
                    if m.arbitration_id in (0x711, 0x712):
                        break
                nagle = cycles(bus, count)
                sock = next(v for v in vars(bus).values() if isinstance(v, socket.socket))
                sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                nodelay = cycles(bus, count)
                print(f"python-can socketcand lockstep cycle, {count} cycles: "
                      f"default socket (Nagle on) {nagle:.3f} ms, TCP_NODELAY {nodelay:.3f} ms")
                bus.shutdown()
            finally:
                ecu.terminate()
                ecu.wait()
        finally:
            vbus.terminate()
            vbus.wait()


if __name__ == "__main__":
    main()
