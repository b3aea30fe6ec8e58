"""The ``subsume`` command line: one parser, commands found through entry points, one
error boundary (:func:`subsume.cli.main.main`)."""

from subsume.cli.main import main

__all__ = ["main"]
