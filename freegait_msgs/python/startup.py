"""How every freegait process handles its stop signals, from the first line of its own code on.

Standard library only, so that it can run before rclpy is imported: a console script's entry
point is ``quietly("<package>.<module>")`` (each package's ``start`` module), which installs the
handler, then imports the executable's module (rclpy, numpy, the node: the longest part of a
node's start-up, a second or more on a loaded machine) and runs its ``main()``. A Ctrl-C or
SIGTERM that arrives during that import ends the process quietly with exit code 0, as one that
arrives while it spins does (``freegait_msgs.node_main.stop_on_signal``).

What no Python code can cover: the interpreter's own start-up and the lookup of the entry point
by the console script that setuptools generates (a small part of a start). A SIGINT there ends the
process with a KeyboardInterrupt traceback and SIGTERM ends it by the signal's default action
(exit code -15), as with any Python program.
"""

from __future__ import annotations

import importlib
import signal
from collections.abc import Callable

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class StopSignals:
    """Records the stop signals a process receives; the first one raises KeyboardInterrupt in the
    main thread, later ones only are recorded (the process is already stopping).

    Not inside a finalizer: a signal handled while a ``__del__`` runs (rclpy's futures have one)
    would be printed as "Exception ignored in ..." and lost. There it raises nothing; rclpy's own
    handler, which runs first once ``rclpy.init`` has installed it, has shut the context down, so
    the spin ends all the same. With ``interrupt`` False no signal raises: a spinning node's loop
    finds the signal recorded and ends between callbacks (``freegait_msgs.node_main.spin``).
    """

    def __init__(self, interrupt: bool = True) -> None:
        self.received: list[int] = []
        self.armed = interrupt  # False: no signal raises (from the start, or once the body ended)
        self.previous = {sig: signal.signal(sig, self.handle) for sig in STOP_SIGNALS}

    def handle(self, signum, frame) -> None:
        self.received.append(signum)
        if len(self.received) == 1 and self.armed and not _in_finalizer(frame):
            raise KeyboardInterrupt

    def restore(self) -> None:
        """Put the previous handlers back; once a stop came, ignore further stops instead."""
        self.armed = False
        for sig in STOP_SIGNALS:
            signal.signal(sig, signal.SIG_IGN if self.received else self.previous[sig])

    def ignore(self) -> None:
        """The process ends: every stop signal from here on is ignored. (Putting back what came
        before would undo the ignoring of a stop that a handler inside recorded: a second Ctrl-C
        would then kill the process by the default action.)"""
        self.armed = False
        for sig in STOP_SIGNALS:
            signal.signal(sig, signal.SIG_IGN)


def _in_finalizer(frame) -> bool:
    while frame is not None:
        if frame.f_code.co_name == "__del__":
            return True
        frame = frame.f_back
    return False


def quietly(module: str) -> Callable[[], int]:
    """The console-script entry point that runs ``module``'s ``main()``, with a stop signal
    during its import (or before its own handling is installed) a quiet stop, exit code 0."""

    def main() -> int:
        stops = StopSignals()
        try:
            return importlib.import_module(module).main()
        except KeyboardInterrupt:
            return 0
        finally:
            stops.ignore()  # main() has returned or raised: the process is ending

    return main
