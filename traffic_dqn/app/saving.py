"""The app's saves, written off the UI thread so that the car keeps driving while files are written.

Nothing here imports pygame or touches the learner: a save is a function that writes and returns
what it wrote; :class:`BackgroundSave` runs one at a time and hands back its outcome once.
"""

from __future__ import annotations

import threading
from collections.abc import Callable


class BackgroundSave:
    """At most one save running in a thread; :meth:`poll` reports its outcome once it is done."""

    def __init__(self) -> None:
        self._thread: threading.Thread | None = None
        self._outcome: tuple[str, bool] | None = None

    @property
    def busy(self) -> bool:
        """A save was started and its outcome not yet polled."""
        return self._thread is not None

    def start(self, write: Callable[[], str]) -> None:
        """Run ``write`` (returns a message saying what it wrote) in a thread; one at a time."""
        if self._thread is not None:
            raise RuntimeError("a save is still running: poll() it first")
        self._outcome = None

        def run() -> None:
            try:
                self._outcome = (write(), False)
            except Exception as err:  # noqa: BLE001 - shown to the user, the app goes on
                self._outcome = (f"save failed: {err}", True)

        self._thread = threading.Thread(target=run, name="traffic-dqn-app-save", daemon=True)
        self._thread.start()

    def poll(self) -> tuple[str, bool] | None:
        """``(message, is_error)`` of a save that has finished since the last poll, else None."""
        if self._thread is None or self._thread.is_alive():
            return None
        self._thread = None
        return self._outcome

    def wait(self) -> tuple[str, bool] | None:
        """Block until the running save (if any) is done; then as :meth:`poll`."""
        if self._thread is not None:
            self._thread.join()
        return self.poll()
