"""Atomic writers for the estimator's outputs (its figures: :mod:`observer.estimate_figures`).

Every writer writes to a temporary file beside the target and then ``os.replace``s it, so
an interrupted run never leaves a half-written file. Floats use :data:`FLOAT_FORMAT`, so
the same result gives the same bytes.
"""

from __future__ import annotations

import csv
import io
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

FLOAT_FORMAT = "%.9g"
#: The process's file-creation mask (read once: os.umask can only be read by setting it).
_UMASK = os.umask(0)
os.umask(_UMASK)


def atomic_write(path: str | Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp_path)`` then move the temporary file onto ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600: give the file the usual mode
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


#: Characters that make :func:`csv.writer` quote a field; carriage return and NUL are not
#: quoted by every Python version's writer, so fields with them are left to it as well.
_CSV_SPECIAL = (",", '"', "\r", "\n", "\0")


def _csv_cells(s: pd.Series, float_format: str | None) -> tuple[list, str] | None:
    """One column's cells as pandas' ``to_csv`` hands them to :func:`csv.writer`, and
    their kind, or None for a dtype left to pandas.

    The conversions are pandas' own (``pandas.core.indexes.base.get_values_for_csv`` with
    ``na_rep=""``), done on the whole column at once: floats without a format as numpy's
    ``astype(str)`` writes them (the shortest text that reads back as the value), with one
    by ``float_format % value``; integers and booleans as Python objects (``csv`` writes
    their ``str``); object and string columns unchanged. Missing values (NaN, None, NA)
    become empty cells. The kind is ``"text"`` (every cell a str), ``"number"`` (Python
    ints or bools) or ``"object"`` (anything).
    """
    dtype = s.dtype
    if isinstance(dtype, pd.StringDtype):
        values = s.array
        cells = np.asarray(values.astype(object))
        cells[np.asarray(pd.isna(values))] = ""
        return cells.tolist(), "text"
    if not isinstance(dtype, np.dtype):
        return None
    values = s.to_numpy()
    if dtype.kind == "f" and dtype.itemsize in (4, 8):
        if float_format is None and dtype.itemsize == 8:
            # pandas' astype(str) gives numpy's float64 str, the same text as Python's repr
            # (both the shortest string that reads back as the value), which is about 1.4
            # times faster
            cells = list(map(repr, values.tolist()))
        elif float_format is None:
            cells = values.astype(str).tolist()
        else:
            cells = [float_format % v for v in values.tolist()]
        for i in np.flatnonzero(np.isnan(values)).tolist():
            cells[i] = ""
        return cells, "text"
    if dtype.kind in "iub":
        return values.tolist(), "number"
    if dtype.kind == "O":
        cells = np.array(values, dtype=object)
        cells[pd.isna(values)] = ""
        return cells.tolist(), "object"
    return None


def csv_text(df: pd.DataFrame, float_format: str | None = FLOAT_FORMAT) -> str:
    """``df`` as CSV text, the bytes of ``df.to_csv(index=False, float_format=float_format,
    lineterminator="\\n")``.

    Numeric, boolean, object and string columns are converted a column at a time (see
    :func:`_csv_cells`) and written by :func:`csv.writer` with pandas' settings (minimal
    quoting, doubled quote characters), which is what pandas does row chunk by row chunk
    with more work per cell. When no field needs quoting (no object column, more than one
    column, no label or text with a comma, quote, line break or NUL) the writer's output is
    the fields joined by commas, and the text is built so, about 6 times faster than the
    writer. Any other frame (another dtype, a label that is not a string, MultiIndex
    columns, no columns) is written by pandas itself.

    Parameters
    ----------
    df : DataFrame
    float_format : str or None
        A ``%`` format for float columns (default :data:`FLOAT_FORMAT`); None: the shortest
        text that reads back as the same float.
    """
    cols = df.columns
    if (isinstance(cols, pd.MultiIndex) or len(cols) == 0
            or not all(isinstance(c, str) for c in cols)
            or not (float_format is None or isinstance(float_format, str))):
        return df.to_csv(index=False, float_format=float_format, lineterminator="\n")
    cells, kinds = [], []
    for j in range(len(cols)):
        ck = _csv_cells(df.iloc[:, j], float_format)
        if ck is None:
            return df.to_csv(index=False, float_format=float_format, lineterminator="\n")
        cells.append(ck[0])
        kinds.append(ck[1])
    labels = list(cols)
    if len(cols) > 1 and "object" not in kinds:
        text = "".join(labels + [c for col, k in zip(cells, kinds, strict=True)
                                  if k == "text" for c in col])
        if not any(ch in text for ch in _CSV_SPECIAL):
            texts = [col if k == "text" else list(map(str, col))
                     for col, k in zip(cells, kinds, strict=True)]
            return "\n".join([",".join(labels), *map(",".join, zip(*texts, strict=True))]) + "\n"
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(labels)
    w.writerows(zip(*cells, strict=True))
    return buf.getvalue()


def write_csv(df: pd.DataFrame, path: str | Path,
              float_format: str | None = FLOAT_FORMAT) -> Path:
    """Write ``df`` as CSV (no index, ``float_format`` (default :data:`FLOAT_FORMAT`; None:
    full round-trip precision, for logs), empty cells for NaN), atomically.

    The bytes are those of pandas' ``to_csv`` with these settings (:func:`csv_text`).
    """
    text = csv_text(df, float_format)
    return atomic_write(path, lambda p: p.write_text(text, encoding="utf-8", newline=""))


def reads_back_unchanged(df: pd.DataFrame) -> bool:
    """Whether reading the file ``write_csv(df, path, float_format=None)`` writes with
    :func:`observer.logs.read_table` (``pandas.read_csv`` with its defaults) gives ``df``
    back: the same labels, index, dtypes and values.

    That holds for a frame with at least one row, a default ``RangeIndex``, distinct
    non-empty string labels, and columns that are float64 (written as the shortest text that
    reads back as the same float; pandas' parser rounds correctly), int64, or of pandas'
    default string dtype without missing values whose every distinct value reads back as
    itself (not as a number, a boolean or a missing value: ``"007"``, ``"True"`` or
    ``"NA"`` do not). The answer is False for anything else, so a True is safe to rely on.

    Parameters
    ----------
    df : DataFrame

    Returns
    -------
    bool
    """
    cols = df.columns
    if (len(df) == 0 or isinstance(cols, pd.MultiIndex) or not cols.is_unique
            or not all(isinstance(c, str) and c for c in cols)
            or not isinstance(df.index, pd.RangeIndex) or df.index.start != 0
            or df.index.step != 1):
        return False
    text, dtypes = {}, {}
    for j in range(len(cols)):
        values = df.iloc[:, j]
        if values.dtype in (np.dtype(np.float64), np.dtype(np.int64)):
            continue
        if not isinstance(values.dtype, pd.StringDtype) or values.isna().any():
            return False
        for k, v in enumerate(pd.unique(values)):
            text[f"{j}.{k}"], dtypes[f"{j}.{k}"] = v, values.dtype
    if not text:
        return True
    # every distinct string in a column of its own: the parser infers each one's type alone,
    # as it may for a chunk of rows holding only that value
    back = pd.read_csv(io.StringIO(csv_text(pd.DataFrame([text], dtype="str"))))
    return all(back[key].dtype == dtypes[key] and back[key].iloc[0] == v
               for key, v in text.items())


def write_estimates_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """``estimates.csv`` (columns :data:`observer.estimate.ESTIMATE_COLUMNS`)."""
    return write_csv(df, path)


def write_observations_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """``observations.csv`` (columns :data:`observer.estimate.OBSERVATION_COLUMNS`)."""
    return write_csv(df, path)


def write_profile_csv(df: pd.DataFrame, path: str | Path) -> Path:
    """``profile.csv`` (columns :data:`observer.estimate.PROFILE_COLUMNS`)."""
    return write_csv(df, path)
