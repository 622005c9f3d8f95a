"""Command line: ``python -m rotordrop reproduce | drop | sweep | bench | book``.

Bad input (a missing file, a value out of range) and a failed drop (``SimulationError``, with its
reason and time) exit with status 2 and one line naming the field; no traceback.
"""
from __future__ import annotations

import argparse
import sys

from . import cli


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m rotordrop", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (add_args, _run) in cli.COMMANDS.items():
        p = sub.add_parser(name, help=cli.HELP[name])
        add_args(p)
    args = parser.parse_args(argv)
    from .book_html import BookBuildError
    from .drop.result import SimulationError
    try:
        return cli.COMMANDS[args.command][1](args) or 0
    except (SimulationError, BookBuildError) as exc:   # numerical failure (reason and time), a failed book
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:              # a path that is missing, a file where a folder is wanted, ...
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
