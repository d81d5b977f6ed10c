"""Every program explains the words a newcomer does not know (``Program.terms``), in one place:
the CLI's ``--help`` and the web's ``/api/programs`` both show them, made from the contract.
"""

from __future__ import annotations

import dataclasses
import re

import pytest

from motionsim import programs
from motionsim.cli.main import NO_COMMAND
from motionsim.core.program import Program, Term

NAMES = list(programs.REGISTRY)
#: the words issue 24 names, and the program that must explain each
NAMED = {"boat": ["bottles", "RAO", "significant wave height (Hs)", "two pi", "metacentric height (GM)"],
         "rocket": ["weathercocking", "launch rod", "rod clear speed", "apogee", "ISA atmosphere", "motor designation (C6-5)"],
         "suspension": ["weighted r.m.s. acceleration", "ISO 8608 road class", "natural frequency", "damping ratio",
                        "dynamic tyre load", "comfort"],
         "jump": ["EVEL", "C_d (folded drag coefficient)"]}
#: command -> the programs whose terms its help shows (a variant's are its parent's command's)
COMMANDS = {name: [name] + [v for v in NAMES if programs.get(v).variant_of == name]
            for name in NAMES if name not in NO_COMMAND and not programs.get(name).variant_of}


def _names_of(prog) -> set[str]:
    """What a term's keys may name: the program's fields, its default run's key figures, its study's figures."""
    figures = set(prog.run(prog.params()).summary)
    return {f.name for f in prog.param_fields()} | figures | set((prog.study or {}).get("metrics", []))


@pytest.mark.parametrize("name", NAMES)
def test_every_program_explains_its_words_in_one_or_two_sentences(name):
    prog = programs.get(name)
    terms = prog.glossary()
    assert len(terms) >= 5, name
    for t in terms:
        text = t["text"]
        assert text.endswith("."), t
        assert 1 <= len(re.findall(r"[.!?](?:\s|$)", text)) <= 2, t
        assert len(text) <= 320, t


@pytest.mark.parametrize("name", NAMES)
def test_a_terms_keys_name_fields_or_key_figures_of_its_program(name):
    prog = programs.get(name)
    known = _names_of(prog)
    bad = [(t["term"], k) for t in prog.glossary() for k in t["keys"] if k not in known]
    assert not bad, bad
    assert any(t["keys"] for t in prog.glossary())


@pytest.mark.parametrize("name,words", sorted(NAMED.items()))
def test_the_words_the_issue_names_are_explained(name, words):
    have = {t["term"] for t in programs.get(name).glossary()}
    assert set(words) <= have, set(words) - have


def test_glossary_takes_a_plain_string_as_a_term_without_keys():
    p = dataclasses.replace(programs.get("reference"), terms={"a": "One.", "b": Term("Two.", ("k_ps2",))})
    assert isinstance(p, Program)
    assert p.glossary() == [{"term": "a", "text": "One.", "keys": []}, {"term": "b", "text": "Two.", "keys": ["k_ps2"]}]


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_each_commands_help_ends_with_its_programs_terms(run_cli, command):
    rc, out, _ = run_cli(command, "--help")
    assert rc == 0
    assert "\nterms:\n" in out
    section = " ".join(out.split("\nterms:\n", 1)[1].split())
    for prog_name in COMMANDS[command]:
        for t in programs.get(prog_name).glossary():
            assert f"{t['term']}:" in section, (command, t["term"])
    first = programs.get(command).glossary()[0]
    assert " ".join(f"{first['term']}: {first['text']}".split()) in section


def test_the_web_sends_each_programs_terms():
    from fastapi.testclient import TestClient

    from motionsim.web import create_app

    with TestClient(create_app(logbook=None)) as client:
        data = client.get("/api/programs").json()
    sent = {p["name"]: p["terms"] for p in data["programs"]}
    assert set(sent) == set(NAMES)
    for name in NAMES:
        assert sent[name] == programs.get(name).glossary(), name
    rocket = {t["term"]: t for t in sent["rocket"]}
    assert "cm" in rocket["weathercocking"]["keys"] and "upwind" in rocket["weathercocking"]["text"]
