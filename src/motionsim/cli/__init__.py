"""Command-line front end: one subcommand per program, each in its own module."""
