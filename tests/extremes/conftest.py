"""Extremes and restart tests (issue 7): the slow tier of ./Alltest --full.

Each test names its cell of the extremes matrix with
``request.node.user_properties.append(("cell", (row, column)))`` (see
membraneCases.cell); the outcome of every cell is collected here and the
matrix is printed, pass/fail per cell, at the end of the session.
"""

import pytest

_CELLS = []


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    cells = [v for k, v in item.user_properties if k == "cell"]
    if not cells:
        return
    row, column = cells[0]
    notes = [v for k, v in item.user_properties if k == "note"]
    if report.when == "call" or (report.when == "setup" and report.failed):
        state = ("pass" if report.passed else
                 "skip" if report.skipped else "FAIL")
        _CELLS.append((row, column, state, "; ".join(notes)))
    elif report.when == "setup" and report.skipped:
        _CELLS.append((row, column, "skip", "slow tier"))


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    # nothing ran (the default tier skips the slow tests): no matrix
    if all(state == "skip" for _, _, state, _ in _CELLS):
        return
    tr = terminalreporter
    tr.section("extremes matrix (issue 7)")
    rows = []
    for row, _, _, _ in _CELLS:
        if row not in rows:
            rows.append(row)
    for row in rows:
        tr.write_line(row)
        for r, column, state, note in _CELLS:
            if r == row:
                tr.write_line("    %-34s %-5s %s" % (column, state, note))
    states = [c[2] for c in _CELLS]
    tr.write_line("matrix cells: %d pass, %d fail, %d skip"
                  % (states.count("pass"), states.count("FAIL"),
                     states.count("skip")))
