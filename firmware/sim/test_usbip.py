#!/usr/bin/env python3
"""The firmware's USB device code enumerated by a USB host it did not write.

    test_usbip.py HMV_USBIP [CAPTURE.pcapng]

HMV_USBIP is the firmware's control-request logic, descriptors and request
handling served as a USB/IP device (sim/hmv_usbip.c); the host is the `usbip`
package from PyPI (pure Python, its own USB/IP client, descriptor parsers and
usbmon-format capture). Over loopback TCP the host imports the device, reads
and parses the device, configuration and string descriptors, sends
SET_ADDRESS, SET_CONFIGURATION, SET_LINE_CODING and SET_CONTROL_LINE_STATE,
then PING, SERVO_POWER, SET_SPEED and GET_ENCODERS frames over the bulk
endpoints. With CAPTURE, the session is written as a pcapng file Wireshark
reads (LINKTYPE_USB_LINUX_MMAPPED, as a usbmon capture).
"""

import importlib
import os
import socket
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))
hp = importlib.import_module("hmvproto")

check = importlib.import_module("checks").Checks("test_usbip")


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def string(conn, index):
    raw = conn.control(0x80, 0x06, 0x0300 | index, 0x0409 if index else 0, 255)
    check(len(raw) >= 2 and raw[0] == len(raw) and raw[1] == 3, f"string descriptor {index}: {raw.hex()}")
    return raw[2:]


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    if len(argv) == 3:
        os.environ["USBIP_PCAPNG"] = os.path.abspath(argv[2])
    import usbip  # the independent host side
    from usbip.core import ConfigurationDescriptor, DeviceDescriptor, EndpointDescriptor, InterfaceDescriptor

    port = free_port()
    dev = subprocess.Popen([argv[1], str(port)], stdout=subprocess.PIPE, text=True)
    try:
        check(dev.stdout.readline().strip() == f"{port} ready", "device served")
        transport = usbip.USBIP("127.0.0.1", port)
        listed = usbip.host.list_devices(transport)
        check(
            len(listed) == 1 and listed[0]["busid"] == "1-1",
            f"OP_REQ_DEVLIST lists the base: {listed}",
        )
        h = usbip.open(busid="1-1", transport=transport, set_config=None)  # GET_DESCRIPTOR(device) inside
        conn = h.conn if hasattr(h, "conn") else h._conn
        dd = DeviceDescriptor.parse(conn.control(0x80, 0x06, 0x0100, 0, 18))
        check(dd.bcdUSB == 0x0200 and dd.bMaxPacketSize0 in (8, 16, 32, 64), f"device descriptor: {dd}")
        check(dd.bDeviceClass in (0x02, 0xEF), f"CDC (or IAD) device class: {dd.bDeviceClass:#x}")
        check(dd.bNumConfigurations == 1, "one configuration")
        conn.control(0x00, 0x05, 7, 0, b"")  # SET_ADDRESS 7
        head = conn.control(0x80, 0x06, 0x0200, 0, 9)
        cfg = ConfigurationDescriptor.parse(head)
        full = conn.control(0x80, 0x06, 0x0200, 0, cfg.wTotalLength)
        check(len(full) == cfg.wTotalLength, f"configuration descriptor {len(full)} of {cfg.wTotalLength} bytes")
        ifaces, eps, i = [], [], 0
        while i + 1 < len(full) and full[i] > 0:
            if full[i + 1] == 4:
                ifaces.append(InterfaceDescriptor.parse(full[i : i + 9]))
            elif full[i + 1] == 5:
                eps.append(EndpointDescriptor.parse(full[i : i + 7]))
            i += full[i]
        check(i == len(full), "descriptors chain to wTotalLength")
        classes = sorted(f.bInterfaceClass for f in ifaces)
        check(classes == [0x02, 0x0A], f"CDC communication + data interfaces: {classes}")
        bulk = [e for e in eps if e.bmAttributes & 3 == 2]
        check(
            sorted(e.bEndpointAddress for e in bulk) == [0x02, 0x82],
            f"bulk OUT 0x02 and IN 0x82: {[hex(e.bEndpointAddress) for e in bulk]}",
        )
        langs = string(conn, 0)
        check(langs[:2] == b"\x09\x04", f"language 0x0409: {langs.hex()}")
        texts = {k: string(conn, getattr(dd, k)).decode("utf-16-le") for k in ("iManufacturer", "iProduct")}
        check(all(texts.values()), f"manufacturer and product strings: {texts}")
        conn.control(0x00, 0x09, cfg.bConfigurationValue, 0, b"")  # SET_CONFIGURATION
        check(conn.control(0x80, 0x08, 0, 0, 1) == bytes([cfg.bConfigurationValue]), "GET_CONFIGURATION")
        comm = next(f.bInterfaceNumber for f in ifaces if f.bInterfaceClass == 0x02)
        coding = struct.pack("<IBBB", 115200, 0, 0, 8)
        conn.control(0x21, 0x20, 0, comm, coding)  # SET_LINE_CODING
        check(conn.control(0xA1, 0x21, 0, comm, 7) == coding, "GET_LINE_CODING returns what was set")
        conn.control(0x21, 0x22, 0x0003, comm, b"")  # SET_CONTROL_LINE_STATE: DTR, RTS

        def request(frame):
            conn.transfer_out(2, frame)
            return hp.parse_stream(bytes(conn.transfer_in(2, 64)))

        r = request(hp.ping(1))
        check(len(r) == 1 and r[0].type == hp.VERSION and r[0].decode()["transports"] & 1, f"PING -> VERSION: {r}")
        r = request(hp.servo_power(2, 1))
        check(len(r) == 1 and r[0].type == hp.ACK, f"SERVO_POWER -> ACK: {r}")
        r = request(hp.set_speed(3, 120, -80))
        check(len(r) == 1 and r[0].type == hp.ACK, f"SET_SPEED -> ACK: {r}")
        r = request(hp.get_encoders(4))
        d = r[0].decode() if r else {}
        check(len(r) == 1 and r[0].type == hp.ENCODERS and d.get("boot_id") == 0x1234, f"GET_ENCODERS: {d}")
        r = request(hp.get_status(5))
        s = r[0].decode() if r else {}
        check(s.get("speed_left") == 120 and s.get("speed_right") == -80, f"STATUS shows the speeds: {s}")
        print(f"  device {dd.idVendor:04x}:{dd.idProduct:04x} {texts}, {len(ifaces)} interfaces, {len(eps)} endpoints")
        print(f"  bulk: VERSION, ACK, ACK, ENCODERS {d}, STATUS speeds {s.get('speed_left')}/{s.get('speed_right')}")
        conn.close()
    finally:
        dev.wait(timeout=10) if dev.poll() is None else None
    if len(argv) == 3:
        usbip.pcap.close()
        size = os.path.getsize(argv[2]) if os.path.exists(argv[2]) else 0
        with open(argv[2], "rb") as f:
            magic = f.read(4)
        check(size > 1000 and magic == b"\x0a\x0d\x0d\x0a", f"pcapng capture written: {size} bytes")
    return check.summary()


if __name__ == "__main__":
    sys.exit(main(sys.argv))
