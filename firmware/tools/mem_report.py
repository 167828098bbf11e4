#!/usr/bin/env python3
"""Print flash and RAM use of a PIC18F4550 build from its .hex and gplink .map.

    mem_report.py firmware.hex firmware.map [--json]
Flash: bytes of program memory (< 0x8000) present in the Intel HEX file.
RAM:   bytes of data memory (< 0x800) covered by udata/idata sections in the map.
"""

import json
import re
import sys

FLASH_SIZE = 32768
RAM_SIZE = 2048


def flash_used(hex_path):
    used = 0
    upper = 0
    with open(hex_path) as f:
        for line in f:
            line = line.strip()
            if not line.startswith(":"):
                continue
            n = int(line[1:3], 16)
            addr = int(line[3:7], 16)
            rtype = int(line[7:9], 16)
            if rtype == 4:
                upper = int(line[9:13], 16) << 16
            elif rtype == 0 and upper + addr < FLASH_SIZE:
                used += n
    return used


def ram_used(map_path):
    """Sum the data sections listed in the gplink map ('Section Info' table)."""
    used = 0
    sec = re.compile(
        r"^\s*(\S+)\s+(udata|idata|udata_acs|udata_ovr|idata_acs)\s+0x([0-9a-fA-F]+)\s+data\s+0x([0-9a-fA-F]+)"
    )
    seen = set()
    with open(map_path, errors="replace") as f:
        for line in f:
            m = sec.match(line)
            if not m:
                continue
            start, size = int(m.group(3), 16), int(m.group(4), 16)
            if start >= RAM_SIZE:
                continue
            key = (start, size)
            if key in seen:
                continue
            seen.add(key)
            used += size
    return used


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    fl = flash_used(argv[1])
    ram = ram_used(argv[2])
    if "--json" in argv:
        print(
            json.dumps(
                {
                    "flash_bytes": fl,
                    "flash_total": FLASH_SIZE,
                    "ram_bytes": ram,
                    "ram_total": RAM_SIZE,
                }
            )
        )
    else:
        print(f"flash: {fl:6d} / {FLASH_SIZE} bytes ({100.0 * fl / FLASH_SIZE:5.1f} %)")
        print(
            f"RAM:   {ram:6d} / {RAM_SIZE} bytes ({100.0 * ram / RAM_SIZE:5.1f} %)  (static data, USB RAM buffers and the 256-byte stack)"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
