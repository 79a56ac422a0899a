"""The base class of every error that is the user's to fix.

A bad recipe key, a missing map, a corrupt brain, a SUMO network that SUMO refuses: each is a
subclass of :class:`TrafficDqnError` whose message names the problem and the fix, so the CLI
catches this one class and prints the message as one line (exit status 2) instead of a traceback.
"""


class TrafficDqnError(Exception):
    """Something the user can fix; the message says what is wrong and how to fix it."""
