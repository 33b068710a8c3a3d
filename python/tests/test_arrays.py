"""A Result's columns are NumPy arrays over memory the Result owns: no copy per sample, and
nothing kept after a Result goes."""
import gc

import numpy as np
import pytest

import gyrosphere


def resident_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 1e6


def test_columns_view_the_results_memory():
    res = gyrosphere.Simulation(gyrosphere.preset("case2")).run(0.5)
    x = res["x"]
    assert x.base is res and not x.flags.owndata and not x.flags.writeable
    assert x.dtype == np.float64 and x.shape == (len(res),) and len(res) == 51
    assert res["x"].ctypes.data == x.ctypes.data, "two looks at a column are one buffer"
    assert res.columns[0] == "t" and len(res.columns) == len(res.column_info) == 48
    del res
    gc.collect()
    assert x[0] == 0 and np.isfinite(x).all(), "the array keeps its Result alive"
    with pytest.raises(KeyError, match="is not a column"):
        gyrosphere.Simulation(gyrosphere.preset("case2")).run(0.01)["nope"]


def test_memory_stays_flat_over_10000_runs():
    # Bound: 2 MB of growth from run 1,000 to run 10,000. One Result kept per run (48 buffers
    # and a summary of about 2.5 kB) would grow it by some 30 MB; measured: under 0.1 MB.
    p = gyrosphere.preset("case2")
    for i in range(1, 10001):
        res = gyrosphere.Simulation(p).run(0.02)
        assert res["x"].base is res
        if i == 1000:
            at_1000 = resident_mb()
    growth = resident_mb() - at_1000
    assert growth < 2.0, f"resident memory grew {growth:.2f} MB from run 1,000 to 10,000"


def test_to_pandas():
    pandas = pytest.importorskip("pandas")
    res = gyrosphere.Simulation(gyrosphere.preset("case2")).run(0.1)
    frame = res.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns) == res.columns
    assert np.array_equal(frame["energy"].to_numpy(), res["energy"])


def test_to_pandas_without_pandas_says_how_to_install_it(monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now fails
    res = gyrosphere.Simulation(gyrosphere.preset("case2")).run(0.01)
    with pytest.raises(ImportError, match="apt-get install python3-pandas"):
        res.to_pandas()
