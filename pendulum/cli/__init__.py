"""The command line: ``python -m pendulum simulate | analyse | track`` (:mod:`.main`)."""

from .main import build_parser, main

__all__ = ["main", "build_parser"]
