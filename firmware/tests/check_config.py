#!/usr/bin/env python3
"""Check the configuration words in the firmware .hex against the settings the
firmware documents, using the option values of gputils' p18f4550.inc.

    check_config.py harmonav.hex [/usr/share/gputils/header/p18f4550.inc]

gpsim does not act on the watchdog configuration (a test program that never
clears the watchdog is not reset), so this is where WDT = ON is verified."""

import re
import sys

WANT = {
    "PLLDIV": "5",
    "CPUDIV": "OSC1_PLL2",
    "USBDIV": "2",
    "FOSC": "HSPLL_HS",
    "PWRT": "ON",
    "BOR": "ON",
    "BORV": "1",
    "VREGEN": "ON",
    "WDT": "ON",
    "WDTPS": "32",
    "CCP2MX": "ON",
    "PBADEN": "OFF",
    "MCLRE": "ON",
    "STVREN": "ON",
    "LVP": "OFF",
    "XINST": "OFF",
    "DEBUG": "OFF",
}
BYTE = {
    "1L": 0x300000,
    "1H": 0x300001,
    "2L": 0x300002,
    "2H": 0x300003,
    "3H": 0x300005,
    "4L": 0x300006,
}


def read_hex(path):
    mem, upper = {}, 0
    with open(path) as f:
        lines = f.read().splitlines()
    for line in lines:
        line = line.strip()
        if not line.startswith(":"):
            continue
        n, a, t = int(line[1:3], 16), int(line[3:7], 16), int(line[7:9], 16)
        if t == 4:
            upper = int(line[9:13], 16) << 16
        elif t == 0:
            for i in range(n):
                mem[upper + a + i] = int(line[9 + 2 * i : 11 + 2 * i], 16)
    return mem


def main(argv):
    hexf = argv[1]
    inc = argv[2] if len(argv) > 2 else "/usr/share/gputils/header/p18f4550.inc"
    opts = {}  # setting -> {option: (byte, value)}
    with open(inc) as f:
        inc_text = f.read()
    for m in re.finditer(
        r"^_([A-Z0-9]+)_([A-Z0-9_]+?)_([1-7][LH])\s+EQU\s+H'([0-9A-F]+)'",
        inc_text,
        re.MULTILINE,
    ):
        opts.setdefault(m.group(1), {})[m.group(2)] = (m.group(3), int(m.group(4), 16))
    mem = read_hex(hexf)
    passed = failed = 0
    for setting, option in WANT.items():
        choices = opts.get(setting, {})
        if option not in choices:
            print(f"FAIL: {setting} = {option} not in {inc}")
            failed += 1
            continue
        byte, val = choices[option]
        mask = 0
        for b, v in choices.values():
            mask |= v ^ val  # bits that tell the options apart
        got = mem.get(BYTE[byte])
        ok = got is not None and (got & mask) == (val & mask)
        print(
            f"{'ok  ' if ok else 'FAIL'} CONFIG{byte} {setting:7s} = {option:10s} mask 0x{mask:02X} "
            f"want 0x{val & mask:02X} got {'none' if got is None else hex(got & mask)}"
        )
        passed += ok
        failed += not ok
    print(f"check_config: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
