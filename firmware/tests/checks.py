"""checks - the pass/fail count of the firmware's test drivers (gpsim, the firmware-in-the-loop
bench, USB/IP), standard library only.

    check = Checks("test_fil")
    check(count == 4, f"four pulses a turn, got {count}")   # a failure is printed, with why
    return check.summary()                                  # prints the counts; 1 if any failed
"""

import sys


class Checks:
    """Counts the checks that passed and failed; a failed one is printed to stderr at once."""

    def __init__(self, name):
        self.name = name
        self.passed = 0
        self.failed = 0

    def __call__(self, cond, what):
        """Counts `cond`; when false, prints "FAIL: what"."""
        if cond:
            self.passed += 1
        else:
            self.failed += 1
            print(f"FAIL: {what}", file=sys.stderr)
        return bool(cond)

    def summary(self):
        """Prints "<name>: P passed, F failed" and returns the exit code (1 if any failed, else 0)."""
        print(f"{self.name}: {self.passed} passed, {self.failed} failed")
        return 1 if self.failed else 0
