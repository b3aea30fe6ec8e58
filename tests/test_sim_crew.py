"""The crew: threads that claim a tick's robots in chunks from one atomic counter."""

import threading

import numpy as np
import pytest
from numba import njit

from subsume.sim.crew import Crew, claim


@njit(nogil=True)
def _mark(counter, chunk, seen, who, thread):
    n = seen.shape[0]
    lo = claim(counter, chunk)
    while lo < n:
        for i in range(lo, min(lo + chunk, n)):
            seen[i] += 1
            who[i] = thread
        lo = claim(counter, chunk)


@njit(nogil=True)
def _fail(counter, thread):
    claim(counter, 1)
    if thread == 1:
        raise ValueError("helper failed")


def test_every_robot_is_claimed_by_exactly_one_thread_in_every_run():
    n = 10_007
    with Crew(3) as crew:
        for chunk in (1, 5, 64, n + 1):
            seen, who = np.zeros(n, np.int64), np.full(n, -1, np.int64)
            crew.run(_mark, lambda i: (crew.counter, chunk, seen, who, i))
            assert (seen == 1).all() and set(np.unique(who)) <= {0, 1, 2}
            assert crew.counter[0] >= n     # each thread's last claim found nothing left


def test_claim_returns_the_old_value_and_adds():
    counter = np.array([5], np.int64)

    @njit
    def twice(c):
        return claim(c, 3), claim(c, 4)

    assert twice(counter) == (5, 8) and counter[0] == 12


def test_a_helper_error_reaches_the_caller_and_the_crew_goes_on():
    with Crew(2) as crew:
        with pytest.raises(ValueError, match="helper failed"):
            crew.run(_fail, lambda i: (crew.counter, i))
        seen, who = np.zeros(50, np.int64), np.zeros(50, np.int64)
        crew.run(_mark, lambda i: (crew.counter, 4, seen, who, i))
        assert (seen == 1).all()


def test_closing_a_crew_ends_its_threads():
    before = threading.active_count()
    crew = Crew(4)
    assert threading.active_count() == before + 3
    crew.close()
    assert threading.active_count() == before
    solo = Crew(1)                      # no helpers: the caller alone
    seen, who = np.zeros(9, np.int64), np.zeros(9, np.int64)
    solo.run(_mark, lambda i: (solo.counter, 2, seen, who, i))
    assert (seen == 1).all() and (who == 0).all()
    solo.close()
