"""The paper's tables next to midair's exact and analytic models (P. Chudinov, Tables 1, 2).

table1() and table2() return lists of dicts (one per cell or row); pass them to
``pandas.DataFrame`` for a table. The values are the library's (midair::paper), the same
as ``midair paper`` prints.
"""
from __future__ import annotations

from . import _core


def table1() -> list:
    """Table 1: 63 cells (7 characteristics x 3 balls x 3 angles), each {"quantity", "symbol",
    "unit", "ball", "v0" m/s, "k" s^2/m^2, "angle" deg, "printed_numeric", "printed_analytic"
    (strings as printed), "exact", "analytic" (midair's), "error_percent" (analytic against
    exact), "numeric_off" (the printed numeric value is off by more than its rounding)}."""
    return _core.table1()


def table2() -> list:
    """Table 2: the optimal angle (deg) and maximum range (m) of the three balls, as printed
    and by midair's exact and analytic models, with the analytic errors in %."""
    return _core.table2()
