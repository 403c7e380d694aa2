"""The run logs' CSV rows (hardware.log): a row of plain Python ints and floats is joined in one
pass of repr (`_row_text`, the drive's per-tick rows), and its text is the cell-by-cell one of
every other row, to the byte: each float's repr, a non-finite one the empty cell."""

from __future__ import annotations

import math
import random
import struct

import numpy as np

from hexapose.hardware.log import CsvLog, _cell, _row_text


def _cell_by_cell(values) -> str:
    return ",".join(_cell(v) for v in values)


def _odd_floats(rng: random.Random, n: int) -> list[float]:
    """floats of every kind repr formats differently: any bit pattern (subnormals, huge
    exponents, NaNs with payloads), signed zeros, the infinities, round and tiny numbers"""
    out = [0.0, -0.0, math.inf, -math.inf, math.nan, 1e16, 1e-5, 9.999999999999999e15, 0.0001, 1.0, -2.5,
           5e-324, 1.7976931348623157e308, 0.1 + 0.2]
    while len(out) < n:
        out.append(struct.unpack("<d", rng.getrandbits(64).to_bytes(8, "little"))[0])
        out.append(rng.uniform(-3.0, 3.0))
    return out


def test_a_row_of_plain_numbers_is_the_cell_by_cell_text_for_every_kind_of_float():
    rng = random.Random(19)
    floats = _odd_floats(rng, 4000)
    for start in range(0, len(floats), 20):
        row = [start, -(2**70) + start, *floats[start:start + 20]]
        assert _row_text(row) == _cell_by_cell(row)
    assert _row_text([1, math.nan, -0.0, math.inf]) == "1,,-0.0,"


def test_rows_with_numpy_scalars_bools_or_text_are_written_cell_by_cell():
    rows = [[np.float64(0.1), 2.0], [np.int64(3), 0.5], [True, 1.5], [1, 2.0, "step+reach"], [np.float32(0.1)],
            [1, None], [np.nan, np.float64(np.inf), "x"]]
    for row in rows:
        assert _row_text(row) == _cell_by_cell(row)
    # a numpy float's cell is its float's repr, not numpy's "np.float64(...)"
    assert _row_text([np.float64(0.25), 1.0]) == "0.25,1.0"


def test_a_csv_log_writes_the_header_and_each_row_as_its_text(tmp_path):
    log = CsvLog(tmp_path / "a.csv", ["k", "x", "y", "clamped"])
    log.row([0, 0.1, math.nan, ""])
    log.row([1, np.float64(1e-7), -0.0, "reach"])
    log.row([2, 3.0, 4.0, 5])
    log.close()
    assert (tmp_path / "a.csv").read_bytes() == b"k,x,y,clamped\n0,0.1,,\n1,1e-07,-0.0,reach\n2,3.0,4.0,5\n"
    assert log.rows == 3
