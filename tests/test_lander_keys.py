"""The lander's one key map (models/lander/keys.py): each key has one action, both front ends can name it."""

import pytest

from motionsim.models.lander import keys


def test_every_key_does_one_thing():
    all_keys = [k for ks in keys.KEYMAP.values() for k in ks]
    assert len(all_keys) == len(set(all_keys))
    assert set(keys.LABELS) == set(keys.KEYMAP)


def test_the_terminal_and_the_browser_name_each_key():
    assert keys.terminal_key("Up") == "up" and keys.terminal_key("Space") == " " and keys.terminal_key("x") == "x"
    assert keys.browser_code("Up") == "ArrowUp" and keys.browser_code("w") == "KeyW"
    assert keys.action_of_terminal_key("x") == "cut_side"
    assert keys.action_of_terminal_key(" ") == "cut_throttle"
    assert keys.action_of_terminal_key("z") is None
    with pytest.raises(ValueError):
        keys.browser_code("F13")


def test_the_served_map_lists_codes_for_every_action():
    rows = keys.keymap()
    assert [r["action"] for r in rows] == list(keys.KEYMAP)
    cut = next(r for r in rows if r["action"] == "cut_side")
    assert cut["codes"] == ["KeyX"] and cut["shown"] == ["X"]
    assert all(len(r["codes"]) == len(r["keys"]) for r in rows)


def test_the_lander_api_serves_the_map():
    from fastapi.testclient import TestClient

    from motionsim.web import create_app

    with TestClient(create_app(logbook=None)) as client:
        got = client.get("/api/lander/options").json()["keys"]
    assert got == keys.keymap()
