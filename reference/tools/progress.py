"""A one-line progress bar on stderr for the long commands (goldens, report, bench)."""
import sys


class Progress:
    """A one-line progress bar on stderr (nothing when stderr is not a terminal)."""

    def __init__(self, total, label):
        self.total, self.label, self.done = total, label, 0
        self.tty = sys.stderr.isatty()

    def step(self, what):
        self.done += 1
        if self.tty:
            filled = int(30 * self.done / max(self.total, 1))
            sys.stderr.write(f"\r{self.label} [{'#' * filled}{'.' * (30 - filled)}] "
                             f"{self.done}/{self.total} {what[:30]:30s}")
            if self.done == self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()
