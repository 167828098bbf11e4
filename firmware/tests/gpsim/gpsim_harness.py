"""Drive gpsim on the firmware's .cod in batch mode and read back what happened.

gpsim always exits 0, so everything is judged from its output: the bytes the
simulated usart module U1 receives from the PIC (printed as <XX> with
U1.console/U1.hex) and a log of writes to LATD (cycle-stamped), from which the
servo pulse edges on RD0 (left) and RD1 (right) are recovered.
"""

import importlib
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
hp = importlib.import_module("hmvproto")

FCY = 12_000_000  # instruction cycles per second at Fosc = 48 MHz
UART_BYTE_CYCLES = FCY * 10 // 115200 + 1
# The PIC's own bit time (SPBRG 103, BRG16, BRGH: 115385 baud): a byte on the
# wire every 1040 cycles is the highest rate its EUSART can receive. gpsim's
# usart module sends 11 bit times per byte (1144 cycles, 91 % of that), so
# tests at full rate drive RC7 with a waveform instead (Scenario.wire).
WIRE_BIT_CYCLES = 104


def us(cycles):
    return cycles * 1e6 / FCY


def cyc(seconds):
    return int(seconds * FCY)


def run_gpsim(stc, timeout):
    """Runs gpsim in batch mode on the command file stc; its output (stdout and stderr)."""
    return subprocess.run(
        ["gpsim", "-i", "-c", stc],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        timeout=timeout,
        text=True,
        errors="replace",
        check=False,
    ).stdout


class Scenario:
    """A timeline of UART transmissions and encoder stimuli for one gpsim run."""

    def __init__(self, cod):
        self.cod = os.path.abspath(cod)
        self.events = []  # (cycle, list of script lines)
        self.stimuli = {}  # pin -> list of (cycle, level)
        self.end = 0
        self.log_latd = True
        self.log_regs = []  # further registers / variables to log writes of
        self.wired = False  # RC7 driven by a waveform (wire()) instead of U1

    def wire(self, start, data, bit=WIRE_BIT_CYCLES):
        """Bytes onto RC7 as an 8N1 waveform, back to back, the first start
        bit at cycle `start`, one bit every `bit` cycles (U1 then only listens).
        Returns the cycle after the last stop bit."""
        self.wired = True
        edges = self.stimuli.setdefault("portc7", [])
        level = edges[-1][1] if edges else 1
        t = start
        for b in data:
            bits = [0] + [(b >> k) & 1 for k in range(8)] + [1]
            for k, v in enumerate(bits):
                if v != level:
                    edges.append((t + k * bit, v))
                    level = v
            t += 10 * bit
        self.end = max(self.end, t)
        return t

    def send(self, cycle, data):
        """Queue bytes into the PIC's RX at the given cycle."""
        self.events.append((cycle, [f"U1.tx = 0x{b:02X}" for b in data]))
        self.end = max(self.end, cycle + len(data) * UART_BYTE_CYCLES)

    def pulses(self, pin, start, count, period, high=None):
        """count rising edges on pin (e.g. 'portb1'), the first at cycle start."""
        high = high or max(1, period // 2)
        edges = self.stimuli.setdefault(pin, [])
        for k in range(count):
            t = start + k * period
            edges += [(t, 1), (t + high, 0)]
        self.end = max(self.end, start + count * period)

    def rising_edges(self, pin):
        """Cycles of the rising edges queued on pin."""
        return [c for c, v in self.stimuli.get(pin, []) if v == 1]

    def script(self, log_path, end):
        s = [
            "processor p18f4550",
            f"load s {self.cod}",
            "p18f4550.BreakOnInvalidRegisterWrite = false",
            "frequency 48000000",
            "module library libgpsim_modules",
            "module load usart U1",
            "U1.rxbaud = 115200",
            "U1.txbaud = 115200",
            "U1.console = true",
            "U1.hex = true",
            "node PIC_tx",
            "node PIC_rx",
            "attach PIC_tx portc6 U1.RXPIN",
        ]
        if not self.wired:
            s.append("attach PIC_rx portc7 U1.TXPIN")
        for i, (pin, edges) in enumerate(sorted(self.stimuli.items())):
            pairs = ", ".join(f"{c}, {v}" for c, v in sorted(edges))
            s += [
                "stimulus asynchronous_stimulus",
                f"initial_state {1 if pin == 'portc7' else 0}",
                "start_cycle 0",
                "{ " + pairs + " }",
                f"name stim{i}",
                "end",
                f"node nstim{i}",
                f"attach nstim{i} stim{i} {pin}",
            ]
        if self.log_latd or self.log_regs:
            s += [f"log on {log_path}"] + (["log w _LATD"] if self.log_latd else [])
            s += [f"log w {r}" for r in self.log_regs]
        for c, lines in sorted(self.events, key=lambda e: e[0]):
            if c >= end:
                break  # a break in the past would never be reached
            s += [f"break c {c}", "run", "echo @@MARK " + str(c)] + lines
        s += [f"break c {end}", "run", "echo @@END", "quit"]
        return "\n".join(s) + "\n"

    def run(self, end=None, timeout=600):
        end = end or self.end + cyc(0.05)
        with tempfile.TemporaryDirectory(prefix="hmv-gpsim-") as d:
            stc = os.path.join(d, "scenario.stc")
            log = os.path.join(d, "latd.log")
            with open(stc, "w") as f:
                f.write(self.script(log, end))
            out = run_gpsim(stc, timeout)
            latd = hp.read_text(log) if os.path.exists(log) else ""
        return Result(out, latd, end)


class Result:
    def __init__(self, out, latd_log, end):
        self.out = out
        self.end = end
        self.completed = "@@END" in out
        self.rx = bytes(int(h, 16) for h in re.findall(r"<([0-9A-Fa-f]{2})>", out))
        self.frames = hp.parse_stream(self.rx)
        self.latd = parse_latd(latd_log)
        self.log_text = latd_log
        self.wdt_resets = len(re.findall(r"(?i)wdt.*(timeout|reset)", out))

    def edges(self, bit):
        """[(cycle, level)] of the changes of LATD bit `bit`."""
        out, last = [], 0
        for c, v in self.latd:
            lv = (v >> bit) & 1
            if lv != last:
                out.append((c, lv))
                last = lv
        return out

    def in_servo_isr(self, cycles, before=300, after=100):
        """The cycles among `cycles` that fall within the high-priority servo
        interrupt of a servo edge (from `before` cycles ahead of a pin change,
        the compare match, to `after` cycles behind it, the routine's end).

        gpsim 0.31 drops an INT1/INT2 edge that arrives while a high-priority
        routine runs (a 30-line assembly program shows it: edges lost in
        proportion to the time spent in a high-priority routine, none when the
        same routine runs at low priority); the PIC18 latches INTxIF whatever
        the CPU does. Encoder tests place their edges clear of these windows
        and check that they were."""
        servo = sorted(c for bit in (0, 1) for c, _ in self.edges(bit))
        out = []
        i = 0
        for t in sorted(cycles):
            while i < len(servo) and servo[i] < t - after:
                i += 1
            if i < len(servo) and servo[i] <= t + before:
                out.append(t)
        return out

    def pulses(self, bit):
        """[(rise_cycle, width_cycles)] of complete high pulses on LATD bit."""
        e = self.edges(bit)
        return [
            (e[i][0], e[i + 1][0] - e[i][0]) for i in range(len(e) - 1) if e[i][1] == 1 and e[i + 1][1] == 0
        ]


def parse_writes(text, name):
    """[(cycle, value)] of the logged writes to register/variable `name`."""
    out = []
    cycle = None
    pat = re.compile(r"Wrote:\s+0x([0-9A-Fa-f]+)\s+to\s+" + re.escape(name) + r"\(")
    for line in text.splitlines():
        m = re.search(r"0x([0-9A-Fa-f]{16})\s+p18f4550", line)
        if m:
            cycle = int(m.group(1), 16)
            continue
        m = pat.search(line)
        if m and cycle is not None:
            out.append((cycle, int(m.group(1), 16)))
    return out


def parse_latd(text):
    """Cycle-stamped values written to LATD from a gpsim 'log w' file."""
    out = []
    cycle = None
    for line in text.splitlines():
        m = re.search(r"0x([0-9A-Fa-f]{16})\s+p18f4550", line)
        if m:
            cycle = int(m.group(1), 16)
            continue
        m = re.search(r"Wrote:\s+0x([0-9A-Fa-f]+)\s+to\s+_LATD\w*\(0x0F8C\)", line)
        if m and cycle is not None:
            out.append((cycle, int(m.group(1), 16)))
    return out


def isr_ranges(map_path, lst_path):
    """Vector, entry and RETFIE address of both interrupt routines."""
    mp = hp.read_text(map_path)
    res = {}
    for name in ("isr_high", "isr_low"):
        m = re.search(
            r"S_main_pic18__" + name + r"\s+code\s+0x([0-9a-f]+)\s+program\s+0x([0-9a-f]+)",
            mp,
        )
        start, size = int(m.group(1), 16), int(m.group(2), 16)
        res[name] = (start, start + size)
    rets = [
        int(m.group(1), 16)
        for m in re.finditer(r"^([0-9a-f]{6})\s+0010\s+retfie", hp.read_text(lst_path), re.MULTILINE)
    ]
    out = {}
    for name, (a, b) in res.items():
        r = [x for x in rets if a <= x < b]
        out[name] = {"vector": 0x08 if name == "isr_high" else 0x18, "retfie": r[-1]}
    return out
