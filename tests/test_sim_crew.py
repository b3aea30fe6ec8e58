"""The crew: threads that claim a tick's robots in chunks from one atomic counter."""

import threading

import numpy as np
import pytest
from numba import njit

from subsume.sim.crew import Crew, claim, enter, leave, new_ctrl


@njit(nogil=True)
def _mark(ctrl, chunk, seen, who, thread, lead):
    enter(ctrl, lead)
    n = seen.shape[0]
    lo = claim(ctrl, chunk)
    while lo < n:
        for i in range(lo, min(lo + chunk, n)):
            seen[i] += 1
            who[i] = thread
        lo = claim(ctrl, chunk)
    leave(ctrl, lead)


@njit(nogil=True)
def _fail(ctrl, thread, lead):
    enter(ctrl, lead)
    claim(ctrl, 1)
    if thread == 1:
        raise ValueError("helper failed")
    leave(ctrl, lead)


def test_every_robot_is_claimed_by_exactly_one_thread_in_every_run():
    n = 10_007
    with Crew(3) as crew:
        for chunk in (1, 5, 64, n + 1):
            seen, who = np.zeros(n, np.int64), np.full(n, -1, np.int64)
            crew.run(_mark, lambda i: (crew.ctrl, chunk, seen, who, i, i == 0))
            assert (seen == 1).all() and set(np.unique(who)) <= {0, 1, 2}
            assert crew.ctrl[0] >= n  # each thread's last claim found nothing left


def test_claim_returns_the_old_value_and_adds():
    ctrl = new_ctrl()
    ctrl[0] = 5

    @njit
    def twice(c):
        return claim(c, 3), claim(c, 4)

    assert twice(ctrl) == (5, 8) and ctrl[0] == 12


def test_a_helper_error_reaches_the_caller_and_the_crew_goes_on():
    with Crew(2) as crew:
        with pytest.raises(ValueError, match="helper failed"):
            crew.run(_fail, lambda i: (crew.ctrl, i, i == 0))
        seen, who = np.zeros(50, np.int64), np.zeros(50, np.int64)
        crew.run(_mark, lambda i: (crew.ctrl, 4, seen, who, i, i == 0))
        assert (seen == 1).all()


def test_closing_a_crew_ends_its_threads():
    before = threading.active_count()
    crew = Crew(4)
    assert threading.active_count() == before + 3
    crew.close()
    assert threading.active_count() == before
    solo = Crew(1)  # no helpers: the caller alone
    seen, who = np.zeros(9, np.int64), np.zeros(9, np.int64)
    solo.run(_mark, lambda i: (solo.ctrl, 2, seen, who, i, i == 0))
    assert (seen == 1).all() and (who == 0).all()
    solo.close()


def test_a_helper_that_fell_asleep_between_calls_still_takes_its_part():
    import time

    with Crew(2) as crew:
        for pause in (0.0, 0.02, 0.0, 0.05):  # 20 ms and 50 ms: far beyond a helper's spin
            time.sleep(pause)
            seen, who = np.zeros(4000, np.int64), np.zeros(4000, np.int64)
            crew.run(_mark, lambda i: (crew.ctrl, 1, seen, who, i, i == 0))
            assert (seen == 1).all()


def test_a_closed_crew_runs_its_calls_on_the_caller():
    crew = Crew(3)
    crew.close()
    seen, who = np.zeros(30, np.int64), np.zeros(30, np.int64)
    crew.run(_mark, lambda i: (crew.ctrl, 4, seen, who, i, i == 0))
    assert crew.n == 1 and (seen == 1).all() and (who == 0).all()
