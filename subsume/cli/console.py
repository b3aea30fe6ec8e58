"""The text output of the commands: a rich console that keeps whole lines in logs, and progress bars.

rich draws for the terminal it finds. On a terminal that is its width; anywhere else (a
log file, a pipe, CI) rich would assume 80 columns and cut table cells to "potential…",
so there the console is given room for the widest table a command prints. Progress bars
are drawn only when a person is watching a terminal; a log gets none of their frames.
rich comes with the ``[sim]`` extra, as every command that prints a table needs the simulator.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rich.console import Console

__all__ = ["LOG_WIDTH", "Report", "console", "progress_bar"]

# wide enough for every table a command prints; a Table is only as wide as its cells need
LOG_WIDTH = 240

Report = Callable[[str, int, int], None]  # (what, done, total)


def console(stderr: bool = False) -> Console:
    """A rich console: the terminal's width on a terminal, :data:`LOG_WIDTH` columns elsewhere."""
    from rich.console import Console

    probe = Console(stderr=stderr)
    return Console(stderr=stderr, highlight=False, width=None if probe.is_terminal else LOG_WIDTH)


@contextmanager
def progress_bar() -> Iterator[Report]:
    """Yield ``report(what, done, total)``; on a terminal it drives a transient rich bar per ``what``."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TaskID, TextColumn, TimeElapsedColumn

    err = console(stderr=True)
    if not err.is_terminal:
        yield lambda what, done, total: None
        return
    tasks: dict[str, TaskID] = {}
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=err, transient=True) as bar:

        def report(what: str, done: int, total: int) -> None:
            if what not in tasks:
                tasks[what] = bar.add_task(what, total=total)
            bar.update(tasks[what], completed=done, total=total)

        yield report
