"""Test-wide environment: pygame renders headless (no window, no display needed)."""

import os

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
