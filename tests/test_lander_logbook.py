"""The honest logbook (issue 27): a flight the autopilot or the assist flew any part of is never manual;
manual and assisted flights have their own best lists; aborted flights are in none; a new record is one."""

import pytest

from motionsim import logbook
from motionsim.core.errors import InputError
from motionsim.models import lander as L


def _fly_autopilot_until(alt_off, seed=3):
    """A fair start flown by the autopilot down to ``alt_off`` m, then by hand with the engine off."""
    s = L.LanderSession("fair", seed, mode="autopilot")
    while not s.done and s.state()["altitude_m"] > alt_off:
        s.step(1)
    s.set_mode("manual")
    s.set_input(0.0, 0.0)
    s.run()
    return s


def test_autopilot_for_any_part_is_never_manual(tmp_path):
    db = tmp_path / "lb.sqlite"
    s = _fly_autopilot_until(4.6)                  # issue 27: off at 4.6 m was logged as a manual flight
    r = s.result()
    assert r["assisted"] and r["autopilot"] and r["modes"] == ["autopilot", "manual"]
    logbook.add_flight(r, s.record, mode=s.inputs[2], path=db)       # the mode in force at the end is manual
    # the web's path: a verdict without the flag, the record's input rows tell
    bare = {k: v for k, v in r.items() if k not in ("assisted", "autopilot", "assist", "modes")}
    logbook.add_flight(bare, s.record, mode="manual", path=db)
    # the assist for one step counts too
    a = L.LanderSession("fair", 4)
    a.set_mode("assist", -2.0)
    a.step(1)
    a.set_mode("manual")
    a.run()
    assert a.result()["assisted"] and not a.result()["autopilot"]
    logbook.add_flight(a.result(), a.record, mode="manual", path=db)
    assert logbook.flights(10, path=db, kind="manual") == []
    assert logbook.flights(10, best=True, path=db, kind="manual") == []
    rows = logbook.flights(10, path=db, kind="assisted")
    assert len(rows) == 3 and all(x["assisted"] and x["mode"] != "manual" for x in rows)
    # a replay of the record knows it too
    assert L.LanderSession.replay(s.record).result()["assisted"]


def test_manual_flight_is_manual_and_best_lists_apart(tmp_path):
    db = tmp_path / "lb.sqlite"
    m = L.LanderSession("fair", 5)
    m.set_input(0.3, 0.0)
    m.run()
    rm = m.result()
    assert not rm["assisted"] and rm["modes"] == ["manual"]
    ap = L.LanderSession("fair", 5, mode="autopilot").run()
    ra = ap.result()
    ab = L.LanderSession("fair", 6)
    ab.step(10)
    ab.abort()
    rb = ab.result()
    assert rb["outcome"] == "aborted"
    assert logbook.best_score("manual", path=db) is None
    assert logbook.is_new_record(rm, "manual", None) == (rm["score"] > 0)
    for sess, r in ((m, rm), (ap, ra), (ab, rb)):
        logbook.add_flight(r, sess.record, mode=sess.inputs[2], path=db)
    manual = logbook.flights(10, best=True, path=db, kind="manual")
    assisted = logbook.flights(10, best=True, path=db, kind="assisted")
    assert [x["outcome"] for x in manual] == [rm["outcome"]]          # the aborted flight is in no best list
    assert [x["score"] for x in assisted] == [ra["score"]]
    assert len(logbook.flights(10, path=db)) == 3                     # but it is in the logbook
    best = logbook.best_score("assisted", path=db)
    assert best == ra["score"]
    assert not logbook.is_new_record(ra, "assisted", best)           # equal is no new record
    assert logbook.is_new_record({**ra, "score": best + 1}, "assisted", best)
    assert not logbook.is_new_record({**rb, "score": 10 ** 6}, "manual", 0)


def test_older_logbook_gains_the_flag(tmp_path):
    import sqlite3

    db = tmp_path / "old.sqlite"
    con = sqlite3.connect(str(db))
    con.executescript(logbook.SCHEMA.replace(",\n    assisted INTEGER", ""))
    con.execute("INSERT INTO flights (flown_at, mode, outcome, score, record) VALUES ('x', 'autopilot', 'good', 900, '{}')")
    con.commit()
    con.close()
    rows = logbook.flights(5, best=True, path=db, kind="assisted")
    assert [r["score"] for r in rows] == [900] and logbook.flights(5, path=db, kind="manual") == []
    with pytest.raises(InputError, match="kind"):
        logbook.flights(5, path=db, kind="robot")
