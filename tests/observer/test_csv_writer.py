"""observer.io's CSV writer: the bytes of pandas' ``to_csv`` for every table the project
writes, including values where a formatter could slip (exponents, signed zero, NaN, huge
integers, strings that need quoting)."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import campus_scenario.table_writers
from observer.io import FLOAT_FORMAT, csv_text, write_csv

FORMATS = [FLOAT_FORMAT, None]

TRICKY_FLOATS = [1e-05, 1e-4, 9.999999999999999e-05, 1e16, 9999999999999998.0, 1e22, 1e23,
                 -0.0, 0.0, np.nan, np.inf, -np.inf, 0.1, 1 / 3, 5e-324,
                 2.2250738585072014e-308, 1.7976931348623157e308, 123456789.123456789,
                 2.0**53, -1.5, 485.6046939251067, 300.1]


def pandas_text(df: pd.DataFrame, float_format: str | None) -> str:
    return df.to_csv(index=False, float_format=float_format, lineterminator="\n")


def own_text(df: pd.DataFrame, float_format: str | None, monkeypatch) -> str:
    """``csv_text`` made to fail if it hands the frame to pandas (the comparison would then
    prove nothing)."""
    with monkeypatch.context() as m:
        m.setattr(pd.DataFrame, "to_csv", lambda *a, **k: pytest.fail("left to pandas"))
        return csv_text(df, float_format)


def tricky_frame() -> pd.DataFrame:
    n = len(TRICKY_FLOATS)
    strings = ["plain", "with,comma", 'with "quote"', "new\nline", "cr\rhere", "", " lead",
               "trail ", "ümlaut ▲", "a;b", "'single'", '"', ",", "nan", "None"]
    strings = (strings * 2)[:n]
    ints = [2**63 - 1, -(2**63), 0, -1, 7] * 5
    with np.errstate(over="ignore"):  # 1.8e308 is inf in float32
        f32 = np.array(TRICKY_FLOATS).astype(np.float32)
    return pd.DataFrame({
        "x": np.array(TRICKY_FLOATS, dtype=np.float64),
        "f32": f32,
        "i": np.array(ints[:n], dtype=np.int64),
        "u": np.full(n, 2**64 - 1, dtype=np.uint64),
        "small": np.arange(n, dtype=np.int32),
        "b": np.arange(n) % 3 == 0,
        "obj": pd.Series(strings, dtype=object).where(np.arange(n) % 5 != 4, None),
        "s": pd.Series(strings, dtype="str").where(np.arange(n) % 4 != 1),
        "mixed": pd.Series([1, 2.5, None, "x", np.nan, True] * 4, dtype=object)[:n].to_numpy(),
        "label with, comma": np.linspace(0.0, 1.0, n),
    })


@pytest.mark.parametrize("float_format", FORMATS)
def test_tricky_values_give_pandas_bytes(float_format, monkeypatch):
    df = tricky_frame()
    ours = own_text(df, float_format, monkeypatch)
    assert ours == pandas_text(df, float_format)
    # the cases this test is about are really in the text
    if float_format is None:
        assert "1e-05," in ours and "1e+16," in ours and "-0.0," in ours and ",inf," in ours
    else:
        assert "1e-05," in ours and "1e+16," in ours and "\n-0," in ours
    assert '"with,comma"' in ours and '"with ""quote"""' in ours and '"new\nline"' in ours
    assert "18446744073709551615" in ours and "-9223372036854775808" in ours
    assert ",True," in ours and ",False," in ours


@pytest.mark.parametrize("float_format", FORMATS)
def test_float_text_matches_pandas_on_random_bit_patterns(float_format, monkeypatch):
    """Every float64 bit pattern is equally likely: all exponents, subnormals, NaN payloads."""
    bits = np.random.default_rng(11).integers(0, 2**64, 100_000, dtype=np.uint64)
    df = pd.DataFrame({"v": bits.view(np.float64), "w": bits[::-1].copy().view(np.float64)})
    assert own_text(df, float_format, monkeypatch) == pandas_text(df, float_format)


@pytest.mark.parametrize("float_format", FORMATS)
@pytest.mark.parametrize("df", [
    pd.DataFrame(columns=["link", "rate_per_min", "count"]),  # no rows, object columns
    pd.DataFrame({"a": np.array([], dtype=float), "b": np.array([], dtype=np.int64)}),
    pd.DataFrame({"only": [""]}),  # an empty string alone on its row is written ""
    pd.DataFrame({"only": [np.nan, np.nan]}),
    pd.DataFrame({"only": pd.Series([None, "x"], dtype=object)}),
    pd.DataFrame(),  # no columns at all: left to pandas
    pd.DataFrame({"t": pd.to_datetime(["2024-01-01", None])}),  # other dtypes: pandas
    pd.DataFrame({"c": pd.Categorical(["a", None, "b"]), "n": pd.array([1, None, 3])}),
    pd.DataFrame({0: [1.5], 1: ["x"]}),  # labels that are not strings: pandas
    pd.DataFrame([[1.0, 2.0]], columns=pd.MultiIndex.from_tuples([("a", "b"), ("a", "c")])),
], ids=["no-rows", "typed-no-rows", "empty-string", "all-nan", "none", "no-columns",
        "datetime", "categorical-nullable", "int-labels", "multiindex"])
def test_edge_frames_give_pandas_bytes(df, float_format, monkeypatch):
    expected = pandas_text(df, float_format)
    fallback = len(df.columns) == 0 or isinstance(df.columns, pd.MultiIndex) or any(
        not isinstance(c, str) or not isinstance(df[c].dtype, np.dtype | pd.StringDtype)
        or df[c].dtype.kind in "mM" for c in df.columns)
    ours = csv_text(df, float_format) if fallback else own_text(df, float_format, monkeypatch)
    assert ours == expected


@pytest.mark.parametrize("float_format", FORMATS)
def test_files_are_pandas_files(tmp_path: Path, float_format):
    """The file on disk, encoding and line ends included, is the one pandas writes."""
    df = tricky_frame()
    ours = write_csv(df, tmp_path / "ours.csv", float_format=float_format)
    df.to_csv(tmp_path / "pandas.csv", index=False, float_format=float_format,
              lineterminator="\n")
    assert ours.read_bytes() == (tmp_path / "pandas.csv").read_bytes()
    assert not list(tmp_path.glob(".*.tmp"))


def test_default_format_and_one_writer():
    df = pd.DataFrame({"r": [1.0 / 3.0]})
    assert csv_text(df) == "r\n0.333333333\n"
    assert csv_text(df, None) == "r\n0.3333333333333333\n"
    assert campus_scenario.table_writers.write_csv is write_csv


@pytest.mark.parametrize("where", ["cell", "label"])
@pytest.mark.parametrize("special", [",", '"', "\r", "\n", "\0", " ", "'", ";", "\t"])
def test_each_character_that_may_need_quoting(special, where, monkeypatch):
    """Frames without an object column are joined by commas unless a field needs quoting;
    each character on its own, in a cell or in a label, gives pandas' bytes."""
    label = f"id{special}" if where == "label" else "id"
    ids = ["a", f"b{special}c" if where == "cell" else "b", ""]
    df = pd.DataFrame({"t": [0.5, np.nan, 2.0], label: pd.Series(ids, dtype="str"),
                       "n": [1, 2, 3], "ok": [True, False, True]})
    assert own_text(df, FLOAT_FORMAT, monkeypatch) == pandas_text(df, FLOAT_FORMAT)
