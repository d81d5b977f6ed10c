"""The local web app: ``motionsim serve``.  ``create_app()`` builds it (FastAPI).

The physics runs here, in Python, through the same ``run()`` the CLI calls; the
browser only draws what the server computed.
"""


def create_app(*args, **kwargs):
    from .app import create_app as _create

    return _create(*args, **kwargs)
