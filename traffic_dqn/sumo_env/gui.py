"""``sumo-gui``: what a simulation with ``gui=True`` shows, and whether it can run here.

The simulation (:mod:`traffic_dqn.sumo_env.simulation`) then runs in ``sumo-gui`` through traci
instead of libsumo; everything else is the same code. The egos are magenta (a colour sumo-gui
draws nothing else in: roads are black, traffic yellow, signals red, yellow and green), the view
follows the first ego at :data:`GUI_VIEW_M` metres across, and each tick of an episode lasts at
least ``step_length`` seconds of wall time, so the drive plays in real time (sumo-gui's Delay box
slows it further); the warm-up and the reset run as fast as SUMO goes.

:func:`check_gui` says before SUMO starts what would keep sumo-gui from running: no program, no
display, or a display where no X server answers.
"""

from __future__ import annotations

import os
import shutil
import socket

from traffic_dqn.sumo_env.scenario import SumoError

EGO_GUI_COLOUR = (255, 0, 255, 255)  # the egos in sumo-gui (RGBA)
GUI_VIEW_M = 200.0  # how much of the network sumo-gui shows around the ego: the frames' 800 cells
GUI_WINDOW = "1024,768"  # sumo-gui's window, pixels


def check_gui(scenario: str) -> None:
    """A :class:`SumoError` naming the fix unless ``sumo-gui`` can run here: its program found
    (as the simulation will look for it) and a display to open its window on."""
    import sumolib

    binary = sumolib.checkBinary("sumo-gui")
    if not (os.path.isfile(binary) or shutil.which(binary)):
        raise SumoError(
            f"scenario {scenario!r}: sumo_gui=True needs the sumo-gui program, and none was "
            "found (in $SUMO_HOME/bin, the eclipse-sumo package or on PATH): pip install "
            "eclipse-sumo (the version of libsumo), or set GUISIM_BINARY to its path"
        )
    instead = ("run on a desktop or under xvfb-run, or watch rendered frames instead "
               "(render_mode='rgb_array'; traffic-dqn evaluate --video drive.gif)")
    display = os.environ.get("DISPLAY")
    if not (display or os.environ.get("WAYLAND_DISPLAY")):
        raise SumoError(f"scenario {scenario!r}: sumo_gui=True needs a display, and DISPLAY "
                        f"is not set here: {instead}")
    if display and not _x_server_answers(display):
        raise SumoError(f"scenario {scenario!r}: sumo_gui=True needs a display, and no X "
                        f"server answers at DISPLAY={display}: {instead}")


def _x_server_answers(display: str) -> bool:
    """Whether something listens where ``display`` (``:N``, ``unix:N``, ``HOST:N``, each with
    an optional ``.SCREEN``) puts its X server; a form not known here counts as answering."""
    host, _, rest = display.rpartition(":")
    number = rest.split(".")[0]
    if not number.isdigit() or "/" in host:
        return True
    if host in ("", "unix"):
        path = f"/tmp/.X11-unix/X{number}"
        addresses = [(socket.AF_UNIX, path), (socket.AF_UNIX, "\0" + path)]  # file, abstract
    else:
        addresses = [(socket.AF_INET, (host, 6000 + int(number)))]
    for family, address in addresses:
        with socket.socket(family, socket.SOCK_STREAM) as probe:
            probe.settimeout(2.0)
            try:
                probe.connect(address)
            except OSError:
                continue
            return True
    return False
