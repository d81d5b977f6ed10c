"""``motionsim serve``: the local web app (FastAPI on uvicorn), loopback by default."""

from __future__ import annotations

import ipaddress
import sys

from ..core.errors import InputError


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def served_names(host: str) -> tuple:
    """The names a request's Host header may give besides loopback's: the address bound, and for a
    wildcard bind (0.0.0.0, ::) this machine's own name and addresses.  Any other name is refused
    (403): a page elsewhere that points its own name at this server (DNS rebinding) gets nothing."""
    names = [host]
    if host in ("0.0.0.0", "::"):
        import socket

        try:
            me = socket.gethostname()
            names += [me, socket.getfqdn()] + [ai[4][0] for ai in socket.getaddrinfo(me, None)]
        except OSError:
            pass
    return tuple(dict.fromkeys(names))


def register(sub, help_text):
    p = sub.add_parser("serve", help=help_text, description=(
        "Start the local web app: play the lander with keyboard or gamepad, run and watch every simulation. "
        "The physics runs in this process; the browser only draws."))
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1, loopback only)")
    p.add_argument("--port", type=int, default=8000, help="port (default 8000; 0 picks a free one)")
    p.add_argument("--open", action="store_true", help="open the app in the default browser")
    p.add_argument("--run-seconds", type=float, default=None,
                   help="longest a run request computes before it is cancelled (default 60 s)")
    p.add_argument("--allow-remote", action="store_true",
                   help="allow a non-loopback --host (anyone who can reach it can use the app)")
    p.set_defaults(func=cmd_serve)


def cmd_serve(args) -> int:
    if not 0 <= args.port <= 65535:
        raise InputError("--port", args.port, "a port number in [0, 65535]")
    if not is_loopback(args.host):
        if not args.allow_remote:
            raise InputError("--host", args.host, "a loopback address (127.0.0.1, ::1, localhost), "
                                                  "or add --allow-remote to listen beyond this machine")
        print(f"warning: listening on {args.host}: anyone who can reach this address can use the app "
              "(no authentication, no encryption)", file=sys.stderr)
    try:
        import uvicorn

        from ..web import create_app
    except ImportError as exc:
        raise InputError("serve", exc.name, 'the web extra: pip install "motionsim[web]"') from None

    kw = {}
    if args.run_seconds is not None:
        if not 0 < args.run_seconds <= 3600:
            raise InputError("--run-seconds", args.run_seconds, "a time in (0, 3600] s")
        kw["run_seconds"] = args.run_seconds
    app = create_app(hosts=served_names(args.host), **kw)
    config = uvicorn.Config(app, host=args.host, port=args.port, log_level="warning", ws_max_size=16384)
    server = uvicorn.Server(config)
    import threading
    import time

    def announce():
        while not server.started:
            if server.should_exit:
                return
            time.sleep(0.05)
        port = args.port
        try:
            port = server.servers[0].sockets[0].getsockname()[1]
        except (IndexError, AttributeError, OSError):
            pass
        host = "127.0.0.1" if args.host in ("0.0.0.0", "::") else args.host
        url = f"http://{'[' + host + ']' if ':' in host else host}:{port}/"
        print(f"motionsim web app on {url} (Ctrl-C to stop)", file=sys.stderr, flush=True)
        if args.open:
            import webbrowser

            webbrowser.open(url)

    threading.Thread(target=announce, daemon=True).start()
    server.run()
    return 0
