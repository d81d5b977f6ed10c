import os

import pytest

# the suite's numbers are the compiled driver's, bit for bit, from the first run (a model's first run
# on a fresh cache is otherwise interpreted while it compiles: core/firstrun.py, tests/test_firstrun.py)
os.environ.setdefault("MOTIONSIM_FIRST_RUN", "compile")


@pytest.fixture
def run_cli(capsys):
    """Run the CLI in-process: returns (exit code, stdout, stderr)."""
    from motionsim.cli.main import main

    def run(*argv):
        try:
            rc = main(list(argv))
        except SystemExit as exc:  # argparse
            rc = exc.code
        out, err = capsys.readouterr()
        return rc, out, err

    return run


@pytest.fixture
def as_user():
    """The CLI as a user without root's powers (tests/unprivileged.py): permission cases fail as for users."""
    import shutil
    import tempfile

    import unprivileged

    if unprivileged.how() is None:
        pytest.skip("running as root, and neither setpriv nor runuser is there to drop root's powers")
    root = tempfile.mkdtemp(prefix="motionsim-user-")  # (pytest's tmp_path is under a 0700 folder of root's)
    try:
        yield unprivileged.Unprivileged(root)
    finally:
        shutil.rmtree(root, ignore_errors=True)


# Fuzz tests run the same generated inputs every time (a CI run is reproducible; a failure
# found once is found again). Set HYPOTHESIS_PROFILE=explore for fresh random inputs.
import os as _os  # noqa: E402

from hypothesis import settings as _hsettings  # noqa: E402

_hsettings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
_hsettings.register_profile("explore", deadline=None, print_blob=True)
_hsettings.load_profile(_os.environ.get("HYPOTHESIS_PROFILE", "ci"))
