"""Progress on long work: tqdm's bar on a terminal, a few plain lines in a log.

A tqdm bar redraws itself with carriage returns. On a terminal that is a bar; written to a
file (``ecosumo run quick --out D 2> log``, a CI job, a batch scheduler) every redraw stays and
the log fills with frames. :func:`progress` decides by where it writes: on a terminal it is
tqdm's bar, as before; anywhere else a :class:`LogProgress`, which writes newline-terminated
lines only -- one at the start, one each time another :data:`LINE_FRACTION` of the work is done
or :data:`LINE_INTERVAL_S` have passed since the last line (but none within
:data:`LINE_MIN_INTERVAL_S` of the last: a job of a few seconds gets its start and end only),
and one at the end with the elapsed time::

    quick: batches: 0/8 batch
    quick: batches: 1/8 batch (12 %), 4.1 s, about 29 s left
    ...
    quick: batches: 8/8 batch, done in 33.0 s

Every long loop of the package uses it, so ``progress=False`` / ``disable=True`` (``--quiet``,
``--json``) silences both forms alike.
"""

from __future__ import annotations

import math
import sys
import time
from typing import IO, Iterable

from tqdm import tqdm

# No monitor thread (tqdm's, which checks every 10 s for a bar that stopped redrawing): the
# study forks its workers after its progress bar exists, and a fork is only sound in a process
# without threads of its own (``study/pool.py`` ``can_fork``; issue 22).
tqdm.monitor_interval = 0

#: A line each time the done share passes another multiple of this.
LINE_FRACTION = 0.1
#: ... or when this long [s] has passed since the last line (work without a total, slow steps).
LINE_INTERVAL_S = 30.0
#: ... but never sooner than this [s] after the last line (the start and end lines excepted).
LINE_MIN_INTERVAL_S = 2.0


def is_terminal(stream) -> bool:
    """True if ``stream`` is an open terminal (a closed or odd stream is not)."""
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):
        return False


def progress(iterable: Iterable | None = None, *, desc: str, total: int | None = None,
             unit: str = "it", initial: int = 0, disable: bool = False, leave: bool = True,
             file: IO[str] | None = None):
    """A progress report over ``iterable`` (or ``total`` steps counted with ``update``).

    Parameters
    ----------
    iterable : iterable, optional
        Iterate over the returned object to advance it; otherwise call ``update(n)``.
    desc : str
        What is being done (``"quick: batches"``).
    total : int, optional
        Steps in all (default ``len(iterable)`` where it has one).
    unit : str
        What one step is (``"batch"``, ``"scenario"``).
    initial : int
        Steps already done (a resumed run).
    disable : bool
        Write nothing.
    leave : bool
        Terminal only: keep the finished bar on screen (tqdm's ``leave``).
    file : text stream, optional
        Where to write (default: ``sys.stderr`` at the time of the call).

    Returns
    -------
    A ``tqdm`` bar if ``file`` is a terminal, else a :class:`LogProgress`; both iterate and
    have ``update(n=1)`` and ``close()``, and are context managers.
    """
    file = sys.stderr if file is None else file
    if total is None and iterable is not None and hasattr(iterable, "__len__"):
        total = len(iterable)
    if not disable and is_terminal(file):
        return tqdm(iterable, desc=desc, total=total, unit=unit, initial=initial, leave=leave,
                    file=file, dynamic_ncols=True)
    return LogProgress(iterable, desc=desc, total=total, unit=unit, initial=initial,
                       disable=disable, file=file)


def format_duration(seconds: float) -> str:
    """``4.1 s``, ``2 min 17 s``, ``1 h 02 min``."""
    if seconds < 60.0:
        return f"{seconds:.1f} s"
    minutes = int(seconds // 60)
    if minutes < 60:
        return f"{minutes} min {int(seconds - 60 * minutes):02d} s"
    return f"{minutes // 60} h {minutes % 60:02d} min"


class LogProgress:
    """Progress as a few newline-terminated lines (module docstring), for logs and pipes.

    Lines are written when the work advances (``update`` or iteration), never from a thread
    of their own, so a step that takes minutes is reported when it ends.
    """

    def __init__(self, iterable: Iterable | None = None, *, desc: str, total: int | None = None,
                 unit: str = "it", initial: int = 0, disable: bool = False,
                 file: IO[str] | None = None) -> None:
        self.iterable = iterable
        self.desc = desc
        self.total = total if total is None else int(total)
        self.unit = unit
        self.n = int(initial)
        self.disable = disable
        self.file = sys.stderr if file is None else file
        self._initial = self.n
        self._start = self._last = time.monotonic()
        self._next_share = self._share_step(self.n) + 1
        self._closed = False
        text = f"{self.desc}: {self._count()}"
        self._write(text + (" already done" if self.n else ""))

    # --- the tqdm interface the package uses ----------------------------------------------

    def __iter__(self):
        if self.iterable is None:
            raise TypeError("LogProgress without an iterable: call update()")
        for item in self.iterable:
            yield item
            self.update()
        self.close()  # not on an error or a break: the line would say "done"

    def update(self, n: int = 1) -> None:
        """``n`` more steps done; a line if another tenth is done or 30 s have passed (and
        2 s since the last line)."""
        self.n += n
        now = time.monotonic()
        step = self._share_step(self.n)
        complete = self.total is not None and self.n >= self.total
        if complete:  # the end line says it (close)
            return
        since = now - self._last
        if since >= LINE_MIN_INTERVAL_S and (step >= self._next_share
                                             or since >= LINE_INTERVAL_S):
            self._next_share = step + 1
            self._last = now
            self._write(f"{self.desc}: {self._count()}{self._timing(now)}")

    def close(self) -> None:
        """The end line, once: steps done and the elapsed time."""
        if self._closed:
            return
        self._closed = True
        elapsed = time.monotonic() - self._start
        self._write(f"{self.desc}: {self._count(share=False)}, done in "
                    f"{format_duration(elapsed)}")

    def __enter__(self) -> "LogProgress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- helpers ------------------------------------------------------------------------------

    def _share_step(self, n: int) -> int:
        """How many whole LINE_FRACTIONs of the total ``n`` steps are (0 without a total)."""
        if not self.total:
            return 0
        return math.floor(n / self.total / LINE_FRACTION + 1e-9)  # 1e-9: 3/10 is 0.3 exactly

    def _count(self, share: bool = True) -> str:
        if self.total is None:
            return f"{self.n} {self.unit}"
        text = f"{self.n}/{self.total} {self.unit}"
        if share and self.n and self.total:
            text += f" ({100.0 * self.n / self.total:.0f} %)"
        return text

    def _timing(self, now: float) -> str:
        elapsed = now - self._start
        text = f", {format_duration(elapsed)}"
        done = self.n - self._initial
        if self.total is not None and done > 0:
            left = elapsed / done * (self.total - self.n)
            text += f", about {format_duration(left)} left"
        return text

    def _write(self, line: str) -> None:
        if self.disable:
            return
        try:
            self.file.write(line + "\n")
            self.file.flush()
        except (ValueError, OSError):  # a closed or broken stream: progress is not worth dying for
            pass
