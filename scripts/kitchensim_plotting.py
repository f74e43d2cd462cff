"""What the kitchensim plotting scripts (plot-run, plot-sweep) share: CSV files read into columns,
figures written atomically, and input errors reported as `prog: message` on stderr with exit 2
(the same contract as the kitchensim CLI).

Importing this module selects matplotlib's Agg backend: the scripts write files and never need
a display. It needs Debian's python3-matplotlib and python3-numpy (run with /usr/bin/python3).
"""
import argparse
import csv
import os
import re
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 100  # figures are sized so that their text reads well at this resolution


class UsageError(Exception):
    """The user's input is unusable (missing folder, missing or unreadable file): exit code 2."""


class Table:
    """A CSV file as columns of text cells, in file order. A cell missing from a short row is ''."""

    def __init__(self, names, columns, path=""):
        self.names = names
        self.columns = columns
        self.path = path

    def __len__(self):
        return len(self.columns[self.names[0]]) if self.names else 0

    def has(self, *names):
        return all(n in self.columns for n in names)

    def text(self, name):
        return self.columns[name]

    def numbers(self, name):
        """The column as floats, NaN where a cell is empty or not a number (no value that row)."""
        return np.array([number(cell) for cell in self.columns[name]], dtype=float)

    def take(self, indices):
        """The rows at indices, as a new Table with the same columns."""
        indices = list(indices)
        return Table(self.names, {n: [c[i] for i in indices] for n, c in self.columns.items()},
                     self.path)

    def where(self, name, value):
        """The rows whose cell in column name equals value."""
        return self.take(i for i, cell in enumerate(self.columns[name]) if cell == value)


def read_table(path):
    """Reads a CSV file with a header row. Raises UsageError if it cannot be read."""
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise UsageError(f"{path}: empty file, expected a header row")
            names = list(dict.fromkeys(h for h in header if h))  # a trailing comma adds no column
            cells = {n: [] for n in names}
            index = {n: header.index(n) for n in names}
            for row in reader:
                if not row:
                    continue
                for n in names:
                    i = index[n]
                    cells[n].append(row[i] if i < len(row) else "")
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise UsageError(f"{path}: cannot read ({e})") from e
    return Table(names, cells, path)


def number(text):
    """The cell as a float; NaN if it is empty or not a number."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def safe_name(text):
    """text usable as a file name: runs of other characters become one underscore."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text)


def save_figure(fig, path, dpi=DPI):
    """Writes fig as a PNG at path atomically (a temporary file in the same folder, then
    os.replace), so that a reader never sees half a file; closes the figure. Returns path."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".",
                               suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=dpi)
        os.chmod(tmp, 0o666 & ~current_umask())  # mkstemp makes 0600; a PNG is as open as any file
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    finally:
        plt.close(fig)
    return path


def current_umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def argument_parser(doc):
    """An ArgumentParser described by the script's docstring (first line above the options,
    the rest below). argparse itself exits with code 2 on bad arguments."""
    first, _, rest = doc.partition("\n")
    return argparse.ArgumentParser(description=first, epilog=rest.strip("\n"),
                                   formatter_class=argparse.RawDescriptionHelpFormatter)


def input_dir(path, what):
    """path if it is a folder, else UsageError naming what was expected there."""
    if not os.path.isdir(path):
        raise UsageError(f"{path}: no such folder (expected {what})")
    return path


def output_dir(path):
    """Creates the output folder (and parents) if needed."""
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise UsageError(f"{path}: cannot create the output folder ({e})") from e
    return path


def run(prog, main):
    """Calls main() and returns its exit code; a UsageError becomes `prog: message` on stderr
    and exit code 2."""
    try:
        return main()
    except UsageError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return 2
